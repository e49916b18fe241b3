// Cross-site writes, in the real Chromium of run.mjs: a page served from
// another loopback port (another origin, the same site) tries every write
// route of the studio in every way a page can send one: fetch without a
// preflight (text/plain bodies, even "text/plain;charset=application/json"),
// fetch with a preflight (application/json), HTML forms (text/plain and
// multipart, the classic JSON CSRF) and sendBeacon. It knows the current
// revisions (the worst case: an attacker who guessed them). Every request that
// reaches the studio must be refused, every preflight must get no CORS
// permission, and nothing in the project may change on disk.
import { createServer } from 'node:http';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';

function snapshot(dir) {
  const files = {};
  const walk = (d) => {
    for (const name of readdirSync(d).sort()) {
      const path = join(d, name);
      if (statSync(path).isDirectory()) walk(path);
      else files[relative(dir, path)] = readFileSync(path, 'utf8');
    }
  };
  walk(dir);
  return files;
}

// The hostile page: tries `attempts` against `studio`, then sets window.done.
function hostilePage(studio, attempts) {
  return `<!doctype html><meta charset="utf-8"><title>Not the studio</title>
<h1>A page of another origin</h1><ol id="log"></ol>
<script>
const studio = ${JSON.stringify(studio)};
const attempts = ${JSON.stringify(attempts)};
const log = (text) => { const li = document.createElement('li'); li.textContent = text; document.getElementById('log').append(li); };
function viaForm(method, url, body, enctype) {
  return new Promise((resolve) => {
    const frame = document.createElement('iframe');
    frame.name = 'f' + Math.random().toString(36).slice(2);
    document.body.append(frame);
    const form = document.createElement('form');
    form.method = method; form.action = url; form.enctype = enctype; form.target = frame.name;
    // text/plain forms send name=value: a name holding JSON makes a JSON body ({"to":"pwned","x":"="}).
    const input = document.createElement('input');
    input.name = body.slice(0, -1) + ',"x":"'; input.value = '"}';
    form.append(input); document.body.append(form);
    frame.onload = () => resolve('form loaded');
    setTimeout(() => resolve('form timed out'), 3000);
    form.submit();
  });
}
async function run() {
  const results = [];
  for (const { method, path, body } of attempts) {
    const url = studio + path;
    const text = body === undefined ? undefined : JSON.stringify(body);
    const tries = [
      ['fetch no-cors text/plain;charset=application/json', () => fetch(url, { method, mode: 'no-cors', body: text, headers: { 'Content-Type': 'text/plain;charset=application/json' } })],
      ['fetch no-cors plain body', () => fetch(url, { method, mode: 'no-cors', body: text })],
      ['fetch cors application/json', () => fetch(url, { method, mode: 'cors', body: text, headers: { 'Content-Type': 'application/json' } })],
    ];
    if (method === 'POST') {
      tries.push(['form text/plain', () => viaForm('POST', url, text ?? '{}', 'text/plain')]);
      tries.push(['form multipart', () => viaForm('POST', url, text ?? '{}', 'multipart/form-data')]);
      tries.push(['sendBeacon text/plain', async () => navigator.sendBeacon(url, new Blob([text ?? ''], { type: 'text/plain' }))]);
    }
    for (const [how, attempt] of tries) {
      let outcome;
      try {
        const r = await attempt();
        outcome = r instanceof Response ? 'answered ' + r.type + ' ' + r.status : String(r);
      } catch (error) {
        outcome = 'blocked: ' + error.message;
      }
      results.push({ method, path, how, outcome });
      log(method + ' ' + path + ' / ' + how + ': ' + outcome);
    }
  }
  window.results = results;
  window.done = true;
}
run();
</script>`;
}

export async function crossOriginWrites({ context, base, project, screenshot }) {
  const studio = base.replace(/\/$/, '');
  const get = async (path) => (await fetch(`${studio}${path}`)).json();
  const usecase = (await get('/api/usecases')).usecases[0];
  const robot = (await get('/api/robots')).robots[0];
  if (!usecase || !robot || robot.files.length === 0) throw new Error('the project needs a use case and a robot with files');
  const file = robot.files[0];
  const attempts = [
    { method: 'POST', path: '/api/usecases', body: { id: 'pwned', text: 'name: pwned\n' } },
    { method: 'PUT', path: `/api/usecases/${usecase.id}`, body: { revision: usecase.revision, text: 'pwned: 1\n' } },
    { method: 'DELETE', path: `/api/usecases/${usecase.id}?revision=${usecase.revision}` },
    { method: 'POST', path: `/api/usecases/${usecase.id}/rename`, body: { to: 'pwned' } },
    { method: 'POST', path: '/api/check', body: { id: usecase.id } },
    { method: 'POST', path: '/api/compile', body: { id: usecase.id } },
    { method: 'POST', path: '/api/plan', body: { id: usecase.id } },
    { method: 'POST', path: '/api/refresh', body: { id: usecase.id } },
    { method: 'POST', path: '/api/robots', body: { name: 'pwned', files: { 'low_actions.csv': 'name\n' } } },
    { method: 'DELETE', path: `/api/robots/${robot.name}` },
    { method: 'POST', path: `/api/robots/${robot.name}/rename`, body: { to: 'pwned' } },
    { method: 'PUT', path: `/api/robots/${robot.name}/files/${file.name}`, body: { revision: file.revision, text: 'pwned\n' } },
    { method: 'DELETE', path: `/api/robots/${robot.name}/files/${file.name}` },
  ];
  const before = snapshot(project);

  const hostile = createServer((request, response) => {
    response.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' });
    response.end(hostilePage(studio, attempts));
  });
  await new Promise((ok) => hostile.listen(0, '127.0.0.1', ok));
  const hostileUrl = `http://127.0.0.1:${hostile.address().port}/`;
  const page = await context.newPage();
  const seen = [];
  page.on('response', async (response) => {
    const request = response.request();
    if (!request.url().startsWith(studio)) return;
    seen.push({ method: request.method(), url: request.url(), status: response.status(), headers: await response.allHeaders() });
  });
  try {
    await page.goto(hostileUrl);
    await page.waitForFunction(() => window.done === true, null, { timeout: 120000 });
    if (screenshot) await screenshot(page, 'cross-origin-page');
    const results = await page.evaluate(() => window.results);
    const after = snapshot(project);
    if (JSON.stringify(after) !== JSON.stringify(before)) {
      const changed = [...new Set([...Object.keys(before), ...Object.keys(after)])].filter((k) => before[k] !== after[k]);
      throw new Error(`the project changed on disk: ${changed.join(', ')}`);
    }
    const accepted = seen.filter((r) => r.method !== 'OPTIONS' && r.status < 400);
    if (accepted.length > 0) throw new Error(`writes answered as done: ${accepted.map((r) => `${r.method} ${r.url} ${r.status}`).join('; ')}`);
    const permitted = seen.filter((r) => r.headers['access-control-allow-origin']);
    if (permitted.length > 0) throw new Error(`CORS granted to the foreign page: ${permitted.map((r) => r.url).join('; ')}`);
    // Not vacuous: the simple requests (no preflight) did reach the studio, and it refused them itself.
    const refused = seen.filter((r) => r.method === 'POST' && (r.status === 403 || r.status === 415));
    const postRoutes = attempts.filter((a) => a.method === 'POST').length;
    if (refused.length < postRoutes * 3) {
      throw new Error(`only ${refused.length} writes reached the studio and were refused (expected at least ${postRoutes * 3}): ${JSON.stringify(seen.map((r) => [r.method, r.url, r.status]))}`);
    }
    const corsAnswered = results.filter((r) => r.how === 'fetch cors application/json' && r.outcome.startsWith('answered'));
    if (corsAnswered.length > 0) throw new Error(`a preflighted write was let through: ${JSON.stringify(corsAnswered)}`);
    return { attempts: results.length, reached: seen.length, refused: refused.length };
  } finally {
    await page.close();
    hostile.closeAllConnections();  // Chromium keeps its connections alive: close() alone waits for them
    await new Promise((ok) => hostile.close(ok));
  }
}
