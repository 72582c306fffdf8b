// Keeps the visitor's work across reloads: the last model (its bytes and file name) and the
// options, in IndexedDB (models can be far larger than localStorage allows). Failures (private
// browsing, storage full or blocked) never break the page: saving reports false, loading null.
const DATABASE = 'popcard';
const STORE = 'work';
const KEY = 'last';

function openDatabase() {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DATABASE, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
    request.onblocked = () => reject(new Error('the saved work is open in an older tab'));
  });
}

async function transaction(mode, work) {
  const database = await openDatabase();
  try {
    return await new Promise((resolve, reject) => {
      const tx = database.transaction(STORE, mode);
      const request = work(tx.objectStore(STORE));
      tx.oncomplete = () => resolve(request.result);
      tx.onerror = () => reject(tx.error);
      tx.onabort = () => reject(tx.error);
    });
  } finally {
    database.close();
  }
}

async function readRecord() {
  return (await transaction('readonly', (store) => store.get(KEY))) ?? {};
}

async function update(fields) {
  try {
    const record = await readRecord();
    await transaction('readwrite', (store) => store.put({ ...record, ...fields, savedAt: Date.now() }, KEY));
    return true;
  } catch {
    return false;
  }
}

/** Remembers the model: name and bytes (an ArrayBuffer, copied). Resolves to whether it was saved. */
export function saveModel(name, buffer) {
  return update({ name, bytes: buffer.slice(0) });
}

/** Remembers the options (a plain, cloneable object). */
export function saveOptions(options) {
  return update({ options });
}

/** The saved work {name, bytes, options} (fields may be missing), or null when there is none. */
export async function loadSaved() {
  try {
    const record = await readRecord();
    return record.name || record.options ? record : null;
  } catch {
    return null;
  }
}
