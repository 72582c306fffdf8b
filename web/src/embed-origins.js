// The origins allowed to embed /embed.html and talk to it, from its ?allow=ORIGIN,ORIGIN
// parameter. Shared by the frame (which answers only these senders) and scripts/serve.mjs
// (which lists them in frame-ancestors), so the two can never disagree.

/** An entry is accepted only when it is exactly an http(s) origin: no path, no wildcard. */
function isOrigin(entry) {
  try {
    const url = new URL(entry);
    return (url.protocol === 'http:' || url.protocol === 'https:') && url.origin === entry;
  } catch {
    return false;
  }
}

/** {listed, rejected}: the valid origins of `allowParam` (comma separated, or null) and the rest. */
export function parseAllowList(allowParam) {
  const listed = [];
  const rejected = [];
  for (const entry of (allowParam ?? '').split(',').map((item) => item.trim()).filter(Boolean)) {
    if (isOrigin(entry)) listed.push(entry);
    else rejected.push(entry);
  }
  return { listed, rejected };
}
