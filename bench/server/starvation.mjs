// Latency of GET /api/info while other clients hold event streams and
// half-sent requests open (the studio's starvation limits, docs/api.md).
//   node bench/server/starvation.mjs --optio build/src/cli/optio [--streams 100] [--slow 100] [--iterations 200]
// Starts `optio studio` on a free loopback port over a copy of examples/,
// measures /api/info alone, then opens the streams (from ten loopback
// addresses) and the half-sent requests (from four more) and measures again.
// Prints median, 95th percentile and maximum in milliseconds.
//
// Measured 2026-12-17 (2 shared cores, Release, 200 requests each):
//   alone                                            median 0.59 ms, p95 5.50 ms, max 10.25 ms
//   beside 100 stream attempts and 100 half-sent     median 0.52 ms, p95 1.99 ms, max 6.69 ms
// (64 streams open, 36 refused with 503 by the stream cap). The server before
// these limits (a fixed pool of 32 threads) gave no answer within 5 s.
import { spawn } from 'node:child_process';
import { cpSync, mkdtempSync, rmSync } from 'node:fs';
import { connect, createServer } from 'node:net';
import { request } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
const args = process.argv.slice(2);
const option = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
const optio = resolve(option('--optio', join(repo, 'build/src/cli/optio')));
const streams = Number(option('--streams', 100));
const slow = Number(option('--slow', 100));
const iterations = Number(option('--iterations', 200));

const freePort = () => new Promise((ok, fail) => {
  const server = createServer();
  server.on('error', fail);
  server.listen(0, '127.0.0.1', () => { const { port } = server.address(); server.close(() => ok(port)); });
});

const info = (port) => new Promise((ok, fail) => {
  const started = process.hrtime.bigint();
  const r = request({ host: '127.0.0.1', port, path: '/api/info', agent: false, timeout: 5000 }, (response) => {
    response.resume();
    response.on('end', () => ok({ status: response.statusCode, ms: Number(process.hrtime.bigint() - started) / 1e6 }));
  });
  r.on('timeout', () => r.destroy(new Error('timed out')));
  r.on('error', fail);
  r.end();
});

// Opens a raw connection from `from`, sends `text`, resolves once `until`
// arrived or after 2 s (or at once without `until`).
const hold = (port, from, text, until) => new Promise((ok, fail) => {
  const socket = connect({ host: '127.0.0.1', port, localAddress: from }, () => {
    socket.write(text);
    if (!until) ok(socket);
    else setTimeout(() => ok(socket), 2000);
  });
  let got = '';
  socket.on('data', (d) => { got += d; if (until && got.includes(until)) ok(socket); });
  socket.on('error', fail);
});

async function measure(port, what) {
  const times = [];
  for (let i = 0; i < iterations; i++) {
    let answer;
    try {
      answer = await info(port);
    } catch (error) {
      console.log(`${what.padEnd(48)} no answer: ${error.message} (request ${i + 1})`);
      return;
    }
    const { status, ms } = answer;
    if (status !== 200) throw new Error(`/api/info answered ${status}`);
    times.push(ms);
  }
  times.sort((a, b) => a - b);
  const at = (q) => times[Math.min(times.length - 1, Math.floor(q * times.length))].toFixed(2);
  console.log(`${what.padEnd(48)} median ${at(0.5)} ms, p95 ${at(0.95)} ms, max ${times.at(-1).toFixed(2)} ms (${iterations} requests)`);
}

const scratch = mkdtempSync(join(tmpdir(), 'optio-bench-server-'));
cpSync(join(repo, 'examples'), join(scratch, 'project'), { recursive: true });
const port = await freePort();
const server = spawn(optio, ['studio', join(scratch, 'project'), '--port', String(port)], { stdio: 'ignore' });
const held = [];
try {
  for (let i = 0; i < 100; i++) {
    try { if ((await info(port)).status === 200) break; } catch { await new Promise((r) => setTimeout(r, 100)); }
  }
  await measure(port, 'alone');
  for (let i = 0; i < streams; i++) {
    const socket = await hold(port, `127.0.1.${1 + (i % 10)}`, 'GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n', '\r\n\r\n');
    held.push(socket);
  }
  await new Promise((r) => setTimeout(r, 200));
  for (let i = 0; i < slow; i++) {
    held.push(await hold(port, `127.0.2.${1 + (i % 4)}`, 'POST /api/usecases HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Le'));
  }
  await measure(port, `beside ${streams} stream attempts and ${slow} half-sent requests`);
} finally {
  for (const socket of held) socket.destroy();
  server.kill('SIGTERM');
  await new Promise((r) => { if (server.exitCode !== null) r(); else server.once('exit', r); setTimeout(r, 3000); });
  rmSync(scratch, { recursive: true, force: true });
}
