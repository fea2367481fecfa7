// The server's API (docs/viewer.md). Every request carries the token the page was opened with
// (needed when the server listens beyond loopback); binary answers are BinaryPackets.
const token = new URLSearchParams(location.search).get('token');

export function apiUrl(path) {
  if (!token) return path;
  return path + (path.includes('?') ? '&' : '?') + 'token=' + encodeURIComponent(token);
}

async function check(res) {
  if (res.ok) return res;
  let message = `HTTP ${res.status}`;
  try { message = (await res.json()).error || message; } catch (e) { /* not JSON */ }
  const err = new Error(message);
  err.status = res.status;
  throw err;
}

export async function getJson(path) {
  return (await check(await fetch(apiUrl(path)))).json();
}

export async function post(path, body) {
  return check(await fetch(apiUrl(path), {
    method: 'POST', body, headers: { 'X-Macromd': '1', 'Content-Type': 'text/plain' } }));
}

// A BinaryPacket: uint32 header length, JSON header, padding to 8, arrays at header offsets.
export function parsePacket(buffer) {
  const length = new DataView(buffer).getUint32(0, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, length)));
  const start = Math.ceil((4 + length) / 8) * 8;
  const kinds = { f32: Float32Array, u32: Uint32Array, u16: Uint16Array };
  header.data = {};
  for (const a of header.arrays) {
    const Kind = kinds[a.type];
    header.data[a.name] = new Kind(buffer, start + a.offset, a.count);
  }
  return header;
}

export async function getPacket(path) {
  return parsePacket(await (await check(await fetch(apiUrl(path)))).arrayBuffer());
}
