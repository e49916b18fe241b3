// The runs' live events (docs/api.md, "Runs"): latency from an executor event
// to an SSE client, and the events per second one studio sustains to 10
// clients.
//   node bench/server/runs_sse.mjs --optio build/src/cli/optio [--iterations 300] [--clients 10] [--seconds 5]
// Starts `optio studio` over a copy of examples/ and a paused simulation of
// the videocall. Latency: each iteration sets battery_level (a new value each
// time) through POST /api/runs/{id}/inject and times until the run's
// variable_update for it arrives on the event stream, so the figure is an
// upper bound that includes the POST (an injection is processed at once, also
// while the run is paused). Measured for a stream of the studio that runs the
// simulation (in-process events) and of a second studio on the same project
// (it follows the run by reading the history every 50 ms, as for `optio run`
// in another process). Throughput: `clients` streams on one run, four posters
// injecting as fast as the studio answers for `seconds`; prints the events
// produced per second and the slowest client's events per second.
import { spawn } from 'node:child_process';
import { cpSync, mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { Agent, request } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
const args = process.argv.slice(2);
const option = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
const optio = resolve(option('--optio', join(repo, 'build/src/cli/optio')));
const iterations = Number(option('--iterations', 300));
const clients = Number(option('--clients', 10));
const seconds = Number(option('--seconds', 5));
const agent = new Agent({ keepAlive: true, maxSockets: 8 });

const freePort = () => new Promise((ok, fail) => {
  const server = createServer();
  server.on('error', fail);
  server.listen(0, '127.0.0.1', () => { const { port } = server.address(); server.close(() => ok(port)); });
});

const call = (port, method, path, body) => new Promise((ok, fail) => {
  const text = body === undefined ? '' : JSON.stringify(body);
  const headers = text ? { 'content-type': 'application/json', 'content-length': Buffer.byteLength(text) } : {};
  const r = request({ host: '127.0.0.1', port, method, path, headers, agent }, (response) => {
    let got = '';
    response.on('data', (d) => { got += d; });
    response.on('end', () => ok({ status: response.statusCode, body: got ? JSON.parse(got) : null }));
  });
  r.on('error', fail);
  r.end(text);
});

// An EventSource: calls onEvent(type, data) for every `event: run`.
const follow = (port, run, onEvent) => {
  const r = request({ host: '127.0.0.1', port, path: `/api/runs/${run}/events`, agent: false }, (response) => {
    let buffer = '';
    response.setEncoding('utf8');
    response.on('data', (chunk) => {
      buffer += chunk;
      let end;
      while ((end = buffer.indexOf('\n\n')) >= 0) {
        const block = buffer.slice(0, end);
        buffer = buffer.slice(end + 2);
        const type = /^event: (.*)$/m.exec(block)?.[1];
        const data = /^data: (.*)$/m.exec(block)?.[1];
        if (type) onEvent(type, data ? JSON.parse(data) : null);
      }
    });
  });
  r.on('error', () => {});
  r.end();
  return r;
};

const studio = async (project) => {
  const port = await freePort();
  const process_ = spawn(optio, ['studio', project, '--port', String(port), '--web-dir', join(project, 'no-web')],
    { stdio: 'ignore' });
  for (let i = 0; i < 100; i++) {
    try { if ((await call(port, 'GET', '/api/info')).status === 200) break; } catch { await new Promise((r) => setTimeout(r, 100)); }
  }
  return { port, process: process_ };
};

const percentile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
const summary = (times) => {
  const sorted = [...times].sort((a, b) => a - b);
  return `p50 ${percentile(sorted, 0.5).toFixed(2)} ms, p99 ${percentile(sorted, 0.99).toFixed(2)} ms, max ${sorted.at(-1).toFixed(2)} ms (${times.length} events)`;
};

async function latency(injectPort, watchPort, run, what) {
  const waiting = new Map();
  const stream = follow(watchPort, run, (type, data) => {
    if (type !== 'run' || data.event !== 'variable_update' || data.variable !== 'battery_level') return;
    const resolveIt = waiting.get(data.value);
    if (resolveIt) { waiting.delete(data.value); resolveIt(process.hrtime.bigint()); }
  });
  await new Promise((r) => setTimeout(r, 300));
  const times = [];
  for (let i = 0; i < iterations; i++) {
    const value = String((i % 90) + 5 + (what.length % 2));
    const arrived = new Promise((r) => waiting.set(value, r));
    const started = process.hrtime.bigint();
    const answer = await call(injectPort, 'POST', `/api/runs/${run}/inject`, { variable: 'battery_level', value: Number(value) });
    if (answer.status !== 200) throw new Error(`inject answered ${answer.status}: ${JSON.stringify(answer.body)}`);
    times.push(Number((await arrived) - started) / 1e6);
  }
  stream.destroy();
  console.log(`${what.padEnd(58)} ${summary(times)}`);
}

async function throughput(port, run) {
  const counts = new Array(clients).fill(0);
  const streams = counts.map((_, i) => follow(port, run, (type) => { if (type === 'run') counts[i]++; }));
  await new Promise((r) => setTimeout(r, 500));
  const before = [...counts];
  let produced = 0;
  const end = Date.now() + seconds * 1000;
  const poster = async (k) => {
    for (let i = 0; Date.now() < end; i++) {
      const answer = await call(port, 'POST', `/api/runs/${run}/inject`, { variable: 'battery_level', value: (i * 4 + k) % 100 });
      if (answer.status === 200) produced++;
    }
  };
  const started = Date.now();
  await Promise.all([0, 1, 2, 3].map(poster));
  const elapsed = (Date.now() - started) / 1000;
  await new Promise((r) => setTimeout(r, 1000));  // let the streams drain
  const delivered = counts.map((c, i) => c - before[i]);
  const slowest = Math.min(...delivered);
  console.log(`${`${clients} clients, ${elapsed.toFixed(1)} s of injections`.padEnd(58)} ` +
    `${(produced / elapsed).toFixed(0)} events/s produced, slowest client ${(slowest / elapsed).toFixed(0)} events/s ` +
    `(${slowest} of ${produced} delivered; ${clients * slowest} events/s over all streams)`);
  for (const s of streams) s.destroy();
}

const scratch = mkdtempSync(join(tmpdir(), 'optio-bench-runs-'));
const project = join(scratch, 'project');
cpSync(join(repo, 'examples'), project, { recursive: true });
const started = [];
try {
  const a = await studio(project);
  started.push(a.process);
  const b = await studio(project);
  started.push(b.process);
  const run = (await call(a.port, 'POST', '/api/runs', { usecase: 'videocall', speed: 1, paused: true })).body.id;
  await latency(a.port, a.port, run, 'injection -> variable_update on SSE, same studio');
  await latency(a.port, b.port, run, 'injection -> variable_update on SSE, other studio (history)');
  await throughput(a.port, run);
  await call(a.port, 'POST', `/api/runs/${run}/control`, { action: 'stop' });
} finally {
  for (const p of started) p.kill('SIGTERM');
  await Promise.all(started.map((p) => new Promise((r) => { if (p.exitCode !== null) r(); else p.once('exit', r); setTimeout(r, 3000); })));
  agent.destroy();
  rmSync(scratch, { recursive: true, force: true });
}
