// A plain static server on a free loopback port for the offline tests: it serves a folder (a copy
// of dist/ that a test changes as a deploy would) and, like many hosts, can answer a missing file
// with index.html (200, text/html), the fallback that used to poison the service worker's cache.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize } from 'node:path';
import { freePort } from './harness';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
  '.svg': 'image/svg+xml',
  '.wasm': 'application/wasm',
  '.onnx': 'application/octet-stream',
};

export interface SiteServer {
  /** `http://127.0.0.1:<port>/`: a new origin, so its own service worker and caches. */
  baseUrl: string;
  /** Every path requested so far, in order (e.g. `/sw.js`). */
  requests: string[];
  close(): Promise<void>;
}

export async function serveSite(
  dir: string,
  options: { htmlFallback: boolean },
): Promise<SiteServer> {
  const port = await freePort();
  const requests: string[] = [];
  const server: Server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    requests.push(path);
    const rel = normalize(path.endsWith('/') ? path + 'index.html' : path).replace(/^[/\\]+/, '');
    let file = join(dir, rel);
    const found = !rel.startsWith('..') && existsSync(file) && statSync(file).isFile();
    if (!found) {
      if (!options.htmlFallback) {
        res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found\n');
        return;
      }
      file = join(dir, 'index.html');
    }
    const body = readFileSync(file);
    res
      .writeHead(200, {
        'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
        'Content-Length': String(body.length),
        'Cache-Control': 'no-cache',
      })
      .end(body);
  });
  await new Promise<void>((ok) => server.listen(port, '127.0.0.1', ok));
  return {
    baseUrl: `http://127.0.0.1:${port}/`,
    requests,
    close: () =>
      new Promise<void>((ok) => {
        server.closeAllConnections();
        server.close(() => ok());
      }),
  };
}
