// /embed.html: Popcard in an iframe for other sites, driven by postMessage. The frame answers
// only the origins of its ?allow=ORIGIN,ORIGIN list (its own origin always), replies only to
// the sender's origin, and ignores everyone else without a word. Protocol (version 1):
//   frame -> parent  {type: 'popcard:ready', version}
//   host -> frame    {type: 'popcard:design', id, model: ArrayBuffer (GLB/glTF), name?, options?}
//   frame -> host    {type: 'popcard:progress', id, stage, fraction}
//                    {type: 'popcard:result', id, report, plan, fold, svg}
//                    {type: 'popcard:error', id, code, message}
import { parseAllowList } from './embed-origins.js';
import './popcard-designer.js';

export const PROTOCOL_VERSION = 1;

const designer = document.querySelector('popcard-designer');
const { listed, rejected } = parseAllowList(new URLSearchParams(location.search).get('allow'));
const allowed = new Set([location.origin, ...listed]);

const pageStyles = new CSSStyleSheet();
pageStyles.replaceSync(`
  html, body { margin: 0; height: 100%; background: #eee9df; }
  popcard-designer { height: 100%; border-radius: 0; }
  .config-error { margin: 0; padding: 6px 10px; font: 14px system-ui, sans-serif; color: #9b2016; }
`);
document.adoptedStyleSheets = [pageStyles];

if (rejected.length > 0) {
  const note = document.createElement('p');
  note.className = 'config-error';
  note.textContent = `Ignored in ?allow=: ${rejected.join(', ')} (each entry must be an origin such as https://example.com)`;
  document.body.prepend(note);
}

function invalid(message) {
  return { code: 'InvalidArgument', message };
}

/** The checked request, or throws {code, message} naming the bad field. */
function readRequest(data) {
  if (typeof data !== 'object' || data === null) throw invalid('the message must be an object with a type field');
  if (data.type !== 'popcard:design')
    throw invalid(`type must be 'popcard:design', got ${JSON.stringify(data.type) ?? 'nothing'}`);
  const { id, model, name = 'model.glb', options } = data;
  if (!(typeof id === 'string' || (typeof id === 'number' && Number.isFinite(id))))
    throw invalid('id must be a string or a finite number');
  let bytes;
  if (model instanceof ArrayBuffer) bytes = model;
  else if (ArrayBuffer.isView(model)) bytes = model.buffer.slice(model.byteOffset, model.byteOffset + model.byteLength);
  else throw invalid(`model must be an ArrayBuffer of GLB or glTF bytes, got ${model === null ? 'null' : typeof model}`);
  if (bytes.byteLength === 0) throw invalid('model is empty: no model data was given');
  if (typeof name !== 'string') throw invalid('name must be a string');
  return { id, bytes, name, options };
}

const decoder = new TextDecoder();

async function answer(request, reply) {
  const onProgress = ({ stage, fraction }) => reply({ type: 'popcard:progress', id: request.id, stage, fraction });
  // Titled with the model's file name, as the page and the CLI title their templates.
  const result = await designer.designModel(request.bytes, {
    name: request.name, options: request.options, exports: ['fold', 'svg'], exportOptions: { title: request.name }, onProgress,
  });
  reply({
    type: 'popcard:result', id: request.id, report: result.report, plan: result.plan,
    fold: decoder.decode(result.files.fold), svg: decoder.decode(result.files.svg),
  });
}

window.addEventListener('message', (event) => {
  if (!allowed.has(event.origin) || !event.source) return;
  const reply = (message) => event.source.postMessage(message, event.origin);
  let request;
  try {
    request = readRequest(event.data);
  } catch (error) {
    const id = event.data?.id;
    reply({ type: 'popcard:error', id: typeof id === 'string' || typeof id === 'number' ? id : null, ...error });
    return;
  }
  document.body.dataset.status = 'designing';
  answer(request, reply).then(
    () => { document.body.dataset.status = 'ready'; },
    (error) => {
      document.body.dataset.status = 'error';
      reply({ type: 'popcard:error', id: request.id, code: error.code ?? 'Internal', message: error.message ?? String(error) });
    });
});

// Tell the parent the frame listens. Posting to an origin the parent does not have is an
// error in the console, so aim at the parent's actual origin when the browser says it
// (ancestorOrigins, else the referrer) and it is allowed; otherwise try each allowed origin.
function parentOrigin() {
  if (location.ancestorOrigins?.length) return location.ancestorOrigins[0];
  try {
    return new URL(document.referrer).origin;
  } catch {
    return null;
  }
}

if (window.parent !== window) {
  const known = parentOrigin();
  const targets = known ? [known].filter((origin) => allowed.has(origin)) : [...allowed];
  for (const origin of targets) window.parent.postMessage({ type: 'popcard:ready', version: PROTOCOL_VERSION }, origin);
}
