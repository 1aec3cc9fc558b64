// The JSON API (/api/, gateway/http/README.md): fetch with the session's CSRF token on writes,
// errors as ApiError carrying the field the server named.

let csrfToken = '';
let onSignedOut = () => {};

export class ApiError extends Error {
  constructor(status, body) {
    super(body.error || `HTTP ${status}`);
    this.status = status;
    this.code = body.code || '';
    this.field = body.field || '';
  }
}

export function whenSignedOut(handler) { onSignedOut = handler; }

export async function api(path, { method = 'GET', json, body, headers = {} } = {}) {
  const sent = { ...headers };
  if (method !== 'GET' && method !== 'HEAD') sent['X-CSRF-Token'] = csrfToken;
  if (json !== undefined) {
    sent['Content-Type'] = 'application/json';
    body = JSON.stringify(json);
  }
  const response = await fetch(path, { method, headers: sent, body, credentials: 'same-origin' });
  const text = await response.text();
  let data = {};
  try { data = text ? JSON.parse(text) : {}; } catch { data = { error: text }; }
  if (!response.ok) {
    if (response.status === 401 && path !== '/api/session') onSignedOut();
    throw new ApiError(response.status, data);
  }
  return data;
}

// The token is sent once; the page keeps only the session (an HTTP-only cookie it cannot read)
// and the CSRF token the reply gives.
export async function signIn(token) {
  const session = await api('/api/session', { method: 'POST', json: { token } });
  csrfToken = session.csrf_token;
  return session;
}

export async function currentSession() {
  const session = await api('/api/session');
  csrfToken = session.csrf_token;
  return session;
}

export async function signOut() {
  await api('/api/session', { method: 'DELETE' });
  csrfToken = '';
}

export function formatBytes(n) {
  const units = ['B', 'KiB', 'MiB', 'GiB', 'TiB'];
  let i = 0;
  while (n >= 1024 && i < units.length - 1) { n /= 1024; i++; }
  return `${n.toFixed(i === 0 ? 0 : 1)} ${units[i]}`;
}

export function element(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'text') node.textContent = value;
    else if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
    else node.setAttribute(key, value);
  }
  for (const child of children) node.append(child);
  return node;
}
