// The only way the web app talks to Optio: the studio's HTTP API (docs/api.md).
import type { CompiledEdge, UseCase } from './model';
import type { ReadRules, RuleSetJson } from './rules';

export interface Diagnostic {
  code: string;
  severity: 'error' | 'warning' | 'info';
  message: string;
  element: string;
  file: string;
  line: number;
  column: number;
  notes: string[];
}
export interface PlanStep { index: number; text: string; action: string; args: string[]; edge: string | null; source?: string; target?: string }
export interface PlanInfo { status: string; message?: string; problem?: string; steps: PlanStep[]; numbered?: string; time_ms?: number }
export interface BundleFile { name: string; kind: 'domain' | 'problem' | 'rules' | 'manifest'; problem?: string; text: string }
export interface RefreshResult { ok: boolean; diagnostics: Diagnostic[]; files: BundleFile[]; plan: PlanInfo; edges?: CompiledEdge[]; time_ms: number }
export interface UseCaseEntry { id: string; revision: string; file: string }
export interface UseCaseDocument { id: string; revision: string; text: string; model: UseCase | null; parse_error?: { message: string; line: number; column: number } }
export interface RobotEntry { name: string; files: { name: string; revision: string }[] }
export interface RobotDocument { name: string; files: { name: string; revision: string; text: string }[] }

// A robot's CSV catalogue as a table (docs/api.md#catalogues). A diagnostic
// about one of its cells carries the cell's row (-1: the header) and column.
export type CatalogueName = 'LowActions' | 'Variables' | 'Speech' | 'Animations';
export const CATALOGUE_NAMES: CatalogueName[] = ['LowActions', 'Variables', 'Speech', 'Animations'];
export interface CatalogueDiagnostic extends Diagnostic { row?: number; cell?: number }
export interface CatalogueDocument {
  robot: string; catalogue: CatalogueName; file: string; exists: boolean; readable: boolean; revision: string;
  required: string[]; optional: string[]; columns: string[]; rows: string[][]; text: string; diagnostics: CatalogueDiagnostic[];
}
export interface CatalogueTable { columns: string[]; rows: string[][] }

export class ApiError extends Error {
  constructor(public status: number, public code: string, message: string, public details: Record<string, unknown>) {
    super(message);
  }
}

// Identifies this tab in the events the server broadcasts, so it can ignore its own.
export const CLIENT_ID = `tab-${Math.random().toString(36).slice(2, 10)}`;

function token(): string {
  const fromUrl = new URLSearchParams(window.location.search).get('token');
  if (fromUrl) sessionStorage.setItem('optio-token', fromUrl);
  return fromUrl ?? sessionStorage.getItem('optio-token') ?? '';
}

export async function call<T>(method: string, path: string, body?: unknown): Promise<T> {
  const headers: Record<string, string> = { 'X-Optio-Client': CLIENT_ID };
  const t = token();
  if (t) headers.Authorization = `Bearer ${t}`;
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  let response: Response;
  let text: string;
  // A connection refused, and an answer cut off half way (the server stopped while sending), alike.
  try {
    response = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
    text = await response.text();
  } catch {
    throw new ApiError(0, 'studio.offline', 'The studio server does not answer. Is `optio studio` still running?', {});
  }
  let data: unknown;
  try {
    data = text ? JSON.parse(text) : null;
  } catch {
    throw new ApiError(response.status, 'studio.bad-answer', `The server answered something unexpected (${response.status}).`, {});
  }
  if (!response.ok) {
    const error = (data as { error?: Record<string, unknown> })?.error ?? {};
    throw new ApiError(response.status, String(error.code ?? 'studio.error'), String(error.message ?? `HTTP ${response.status}`), error);
  }
  return data as T;
}

// A URL for what the browser fetches by itself (downloads, EventSource), with the token.
export function authedUrl(path: string): string {
  const t = token();
  return t ? `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(t)}` : path;
}

export const api = {
  listUseCases: () => call<{ usecases: UseCaseEntry[] }>('GET', '/api/usecases').then((r) => r.usecases),
  readUseCase: (id: string) => call<UseCaseDocument>('GET', `/api/usecases/${encodeURIComponent(id)}`),
  createUseCase: (id: string, model: UseCase) => call<UseCaseDocument>('POST', '/api/usecases', { id, model }),
  saveUseCase: (id: string, revision: string, model: UseCase) =>
    call<{ id: string; revision: string }>('PUT', `/api/usecases/${encodeURIComponent(id)}`, { revision, model }),
  renameUseCase: (id: string, to: string) => call<{ id: string; revision: string }>('POST', `/api/usecases/${encodeURIComponent(id)}/rename`, { to }),
  deleteUseCase: (id: string, revision: string) =>
    call<unknown>('DELETE', `/api/usecases/${encodeURIComponent(id)}?revision=${encodeURIComponent(revision)}`),
  listRobots: () => call<{ robots: RobotEntry[] }>('GET', '/api/robots').then((r) => r.robots),
  readRobot: (name: string) => call<RobotDocument>('GET', `/api/robots/${encodeURIComponent(name)}`),
  readCatalogue: (robot: string, catalogue: CatalogueName) =>
    call<CatalogueDocument>('GET', `/api/robots/${encodeURIComponent(robot)}/catalogues/${catalogue}`),
  checkCatalogue: (robot: string, catalogue: CatalogueName, table: CatalogueTable) =>
    call<{ ok: boolean; diagnostics: CatalogueDiagnostic[] }>('POST', `/api/robots/${encodeURIComponent(robot)}/catalogues/${catalogue}/check`, table),
  saveCatalogue: (robot: string, catalogue: CatalogueName, revision: string, table: CatalogueTable) =>
    call<CatalogueDocument>('PUT', `/api/robots/${encodeURIComponent(robot)}/catalogues/${catalogue}`, { revision, ...table }),
  refresh: (id: string, model: UseCase, problem: string) => call<RefreshResult>('POST', '/api/refresh', { id, model, problem }),
  plan: (id: string, model: UseCase, problem: string) =>
    call<{ ok: boolean; diagnostics: Diagnostic[]; plan: PlanInfo }>('POST', '/api/plan', { id, model, problem }),
  readRules: (text: string) => call<ReadRules>('POST', '/api/rules/read', { text }),
  writeRules: (rules: Partial<RuleSetJson>) => call<{ text: string; high_to_low: string[]; low_to_high: string[] }>('POST', '/api/rules/write', rules),
  bundleUrl: (id: string) => {
    const t = token();
    return `/api/usecases/${encodeURIComponent(id)}/bundle${t ? `?token=${encodeURIComponent(t)}` : ''}`;
  },
  events: (onEvent: (type: string, data: Record<string, unknown>) => void): (() => void) => {
    const t = token();
    const source = new EventSource(`/api/events${t ? `?token=${encodeURIComponent(t)}` : ''}`);
    for (const type of ['saved', 'created', 'renamed', 'deleted']) {
      source.addEventListener(type, (event) => {
        try {
          onEvent(type, JSON.parse((event as MessageEvent).data));
        } catch {
          /* a malformed event is ignored; the next save still checks the revision */
        }
      });
    }
    return () => source.close();
  },
};

// CSV catalogue text -> rows (RFC 4180 quotes), for browsing a robot's catalogues.
export function parseCsv(text: string): string[][] {
  const rows: string[][] = [];
  let row: string[] = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; i++; }
      else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; }
    else if (c === '\n' || c === '\r') {
      if (c === '\r' && text[i + 1] === '\n') i++;
      row.push(field); field = '';
      if (row.some((f) => f.length > 0)) rows.push(row);
      row = [];
    } else field += c;
  }
  row.push(field);
  if (row.some((f) => f.length > 0)) rows.push(row);
  return rows;
}
