// @vitest-environment jsdom
// The API client when the studio goes away: a request refused, or an answer
// cut off half way (the server stopped while sending), is the studio.offline
// error the banner shows, never a raw network exception. A real HTTP server on
// a free loopback port plays the studio.
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ApiError, call } from '../src/api';

let server: Server;
let base = '';
beforeAll(async () => {
  server = createServer((request, response) => {
    if (request.url === '/cut') {
      // Promises 1000 bytes, sends a few, then drops the connection.
      response.writeHead(200, { 'Content-Type': 'application/json', 'Content-Length': '1000' });
      response.write('{"usecases": [', () => response.destroy());
    } else {
      response.writeHead(200, { 'Content-Type': 'application/json' });
      response.end('{"ok": true}');
    }
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});
afterAll(async () => { await new Promise((resolve) => server.close(resolve)); });

const failure = (promise: Promise<unknown>) => promise.then(() => null, (e: unknown) => e);

describe('API client', () => {
  it('reads a whole answer', async () => {
    expect(await call('GET', `${base}/ok`)).toEqual({ ok: true });
  });

  it('an answer cut off half way is studio.offline (regression: the body read threw a raw TypeError)', async () => {
    const error = await failure(call('GET', `${base}/cut`));
    expect(error).toBeInstanceOf(ApiError);
    expect(error).toMatchObject({ status: 0, code: 'studio.offline' });
  });

  it('a refused connection is studio.offline', async () => {
    const closed = createServer();
    await new Promise<void>((resolve) => closed.listen(0, '127.0.0.1', resolve));
    const port = (closed.address() as AddressInfo).port;
    await new Promise((resolve) => closed.close(resolve));
    expect(await failure(call('GET', `http://127.0.0.1:${port}/`))).toMatchObject({ code: 'studio.offline' });
  });
});
