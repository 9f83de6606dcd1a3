// The dev server's /policies/ route (vite.config.ts, policiesPlugin) without starting Vite: a
// malformed URL gets a 400 with one line, not a stack trace; a served file and the manifest still
// come back, and a name outside the list is passed on.
import type { IncomingMessage, ServerResponse } from 'node:http';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { ViteDevServer } from 'vite';
import { policiesPlugin } from '../../vite.config';

type Middleware = (req: IncomingMessage, res: ServerResponse, next: () => void) => void;

function route(): Middleware {
  let handler: Middleware | null = null;
  const server = {
    middlewares: {
      use: (path: string, fn: Middleware) => {
        expect(path).toBe('/policies/');
        handler = fn;
      },
    },
  };
  const plugin = policiesPlugin(join(__dirname, '..', '..', 'policies'));
  (plugin.configureServer as (s: ViteDevServer) => void)(server as unknown as ViteDevServer);
  if (!handler) throw new Error('the plugin registered no middleware');
  return handler;
}

function request(url: string) {
  const got = { status: 200, headers: {} as Record<string, string>, body: '', next: false };
  const res = {
    set statusCode(s: number) {
      got.status = s;
    },
    setHeader: (k: string, v: string) => {
      got.headers[k.toLowerCase()] = v;
    },
    end: (b?: string | Buffer) => {
      got.body = b === undefined ? '' : String(b);
    },
  };
  route()({ url } as IncomingMessage, res as unknown as ServerResponse, () => {
    got.next = true;
  });
  return got;
}

describe('dev server /policies/', () => {
  it('answers a malformed %-escape with 400 and one line', () => {
    const r = request('/catch%E0%A4%A.onnx');
    expect(r.status).toBe(400);
    expect(r.headers['content-type']).toMatch(/^text\/plain/);
    expect(r.body).toBe(
      'bad request: /policies/catch%E0%A4%A.onnx is not a valid URL path (malformed %-escape)\n',
    );
  });

  it('still serves the manifest and the listed files, and passes other names on', () => {
    const manifest = request('/manifest.json');
    expect(manifest.status).toBe(200);
    expect(JSON.parse(manifest.body).files).toContain('env-spec.json');
    const spec = request('/env%2Dspec.json?v=1');
    expect(spec.headers['content-type']).toBe('application/json');
    expect(JSON.parse(spec.body)).toHaveProperty('sha256');
    expect(request('/../package.json').next).toBe(true);
  });
});
