// A file uploaded in chunks (POST /api/uploads, PUT /api/uploads/ID?offset=N). A chunk that
// fails in transit is not an error: the page asks the gateway which bytes it has and goes on
// from there, so an upload cut in the middle resumes instead of starting over.
import { api, ApiError } from './api.js';
import { sha256OfFile } from './sha256.js';

const kDefaultChunkBytes = 4 << 20;
const kMaxRetries = 8;

function chunkBytes() {
  // ?chunk_kib=N on the page's address: smaller chunks (for trying resumption by hand, tests).
  const kib = Number(new URLSearchParams(location.search).get('chunk_kib'));
  return kib > 0 ? kib * 1024 : kDefaultChunkBytes;
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Uploads `file`; `report(phase, fraction, note)` follows it. Returns the stored blob's record.
export async function uploadFile(file, report) {
  const sha256_hex = await sha256OfFile(file, (f) => report('hashing', f));
  let state = await api('/api/uploads', {
    method: 'POST',
    json: { name: file.name, size_bytes: String(file.size), sha256_hex, media_type: file.type },
  });
  if (state.received > 0) report('uploading', state.received / file.size, 'resumed');
  const chunk = chunkBytes();
  let failures = 0;
  let resumes = 0;
  while (!state.blob) {
    const end = Math.min(state.received + chunk, file.size);
    try {
      state = await api(`/api/uploads/${state.upload_id}?offset=${state.received}`, {
        method: 'PUT',
        body: file.slice(state.received, end),
        headers: { 'Content-Type': 'application/octet-stream' },
      });
      failures = 0;
    } catch (error) {
      // A refusal (bad digest, no permission, too large) is final; a cut connection is not.
      const refused = error instanceof ApiError && error.status !== 409 && error.status < 500;
      if (refused || ++failures > kMaxRetries) throw error;
      resumes++;
      report('uploading', state.received / file.size, `connection lost; resuming (${resumes})`);
      await sleep(200 * failures);
      state = await api(`/api/uploads/${state.upload_id}`);
    }
    report('uploading', file.size ? state.received / file.size : 1,
           resumes ? `resumed ${resumes}×` : '');
  }
  return state.blob;
}
