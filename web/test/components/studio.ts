// The real parts the component tests render against: a scratch project holding
// the example robots and use cases, served by a real `optio studio` on a free
// loopback port, and the example models read from examples/. The components
// call the studio's HTTP API (src/api.ts) with the paths a page uses
// ("/api/rules/read"); fetch here resolves them against the studio, as the
// page's own origin would.
//
// The binary is ../build/src/cli/optio (scripts/setup.sh builds it) or $OPTIO.
import { spawn, type ChildProcess } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { cleanup } from '@testing-library/react';
import { afterAll, afterEach, beforeAll, vi } from 'vitest';
import { parse } from 'yaml';
import { api } from '../../src/api';
import { compiledEdges, type CompiledEdges, type UseCase } from '../../src/model';

// jsdom replaces URL, which node:fs does not take: plain paths.
const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../../..');
export const examplePath = (path: string) => join(repo, 'examples', path);

// An example use case as the studio opens it (the model the YAML holds).
export function example(name: string): UseCase {
  return parse(readFileSync(examplePath(`usecases/${name}.yaml`), 'utf8')) as UseCase;
}

export interface Studio { base: string; project: string }

function optioBinary(): string {
  const path = process.env.OPTIO ? resolve(process.env.OPTIO) : join(repo, 'build/src/cli/optio');
  if (!existsSync(path)) {
    throw new Error(`the component tests run against a real optio studio, and ${path} does not exist: build it first ` +
      '(scripts/setup.sh, or cmake --build build --target optio) or point OPTIO at a binary');
  }
  return path;
}

// Starts the studio on port 0 and resolves with the address it prints first
// ("Optio Studio: http://127.0.0.1:PORT/"); rejects if it exits before.
function start(binary: string, project: string): Promise<{ child: ChildProcess; base: string }> {
  return new Promise((resolveStart, rejectStart) => {
    const child = spawn(binary, ['studio', project, '--port', '0', '--web-dir', join(project, 'no-web-app')], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const onData = (chunk: Buffer) => {
      out += chunk.toString();
      const found = /Optio Studio: (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out.slice(0, 4096));
      if (found) {
        child.stdout?.off('data', onData);
        resolveStart({ child, base: found[1] });
      }
    };
    child.stdout?.on('data', onData);
    child.stderr?.on('data', (chunk: Buffer) => { out += chunk.toString(); });
    child.once('error', rejectStart);
    child.once('exit', (code) => rejectStart(new Error(`optio studio exited (${code}) before answering:\n${out}`)));
  });
}

// Call once per test file: a fresh project and studio for the file's tests,
// React Testing Library's cleanup after each test, the studio stopped at the end.
export function withStudio(useCases: readonly string[] = []): Studio {
  const studio: Studio = { base: '', project: '' };
  let child: ChildProcess | undefined;
  let scratch = '';
  beforeAll(async () => {
    const binary = optioBinary();
    scratch = mkdtempSync(join(tmpdir(), 'optio-components-'));
    studio.project = join(scratch, 'project');
    mkdirSync(join(studio.project, 'usecases'), { recursive: true });
    cpSync(examplePath('robots'), join(studio.project, 'robots'), { recursive: true });
    for (const name of useCases) cpSync(examplePath(`usecases/${name}.yaml`), join(studio.project, 'usecases', `${name}.yaml`));
    const started = await start(binary, studio.project);
    child = started.child;
    studio.base = started.base;
    const realFetch = globalThis.fetch;
    vi.stubGlobal('fetch', (input: string | URL | Request, init?: RequestInit) =>
      realFetch(typeof input === 'string' ? new URL(input, studio.base) : input, init));
  });
  afterEach(() => cleanup());
  afterAll(async () => {
    vi.unstubAllGlobals();
    if (child && child.exitCode === null) {
      const exited = new Promise((r) => child!.once('exit', r));
      child.kill('SIGTERM');
      await exited;
    }
    if (scratch) rmSync(scratch, { recursive: true, force: true });
  });
  return studio;
}

// What the studio shows for a model: its compiled arrows (parameters,
// changes) and diagnostics, from the server's refresh, as App.tsx gets them.
export async function compile(id: string, model: UseCase, problem?: string): Promise<{ compiled: CompiledEdges; diagnostics: Awaited<ReturnType<typeof api.refresh>>['diagnostics'] }> {
  const result = await api.refresh(id, model, problem ?? model.problems?.[0]?.name ?? '');
  return { compiled: compiledEdges(result.edges), diagnostics: result.diagnostics };
}
