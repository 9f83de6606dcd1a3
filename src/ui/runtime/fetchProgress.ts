// fetch() of a binary file with byte progress, for the policy loader's visible progress bar.

export class FetchError extends Error {}

/** Download `url`; `onProgress(loaded, total)` with total 0 when the server gives no length. */
export async function fetchBytes(
  url: string,
  onProgress: (loadedBytes: number, totalBytes: number) => void,
): Promise<Uint8Array> {
  let response: Response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new FetchError(`could not fetch ${url}: ${e instanceof Error ? e.message : String(e)}`);
  }
  if (!response.ok)
    throw new FetchError(`${url} answered ${response.status} ${response.statusText}`.trim());
  const total = Number(response.headers.get('Content-Length') ?? 0) || 0;
  if (!response.body) {
    const bytes = new Uint8Array(await response.arrayBuffer());
    onProgress(bytes.length, total || bytes.length);
    return bytes;
  }
  const reader = response.body.getReader();
  const chunks: Uint8Array[] = [];
  let loaded = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    loaded += value.length;
    onProgress(loaded, total);
  }
  const bytes = new Uint8Array(loaded);
  let offset = 0;
  for (const c of chunks) {
    bytes.set(c, offset);
    offset += c.length;
  }
  return bytes;
}
