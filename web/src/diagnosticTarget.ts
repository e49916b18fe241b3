// Where a diagnostic of the Problems tab leads (docs/studio.md#diagnostics):
// a box or an arrow on the canvas, a problem in the start-and-goal form, an
// entry of the sidebar (type, object, predicate, function, interruption, the
// low-to-high rules), or a row of one of the robot's catalogues. Pure:
// diagnosticTarget.test.ts.
import type { CatalogueName, Diagnostic } from './api';
import { elementWords } from './conflicts';
import type { UseCase } from './model';

export type SidebarKind = 'type' | 'object' | 'predicate' | 'function' | 'event' | 'low-to-high';
export type DiagnosticTarget =
  | { kind: 'state' | 'edge'; id: string }
  | { kind: 'problem'; name: string }
  | { kind: 'sidebar'; section: SidebarKind; name: string }
  | { kind: 'catalogue'; catalogue: CatalogueName; name: string };

// The key of a sidebar entry, as Sidebar marks its items (data-sidebar-key).
export const sidebarKey = (section: SidebarKind, name: string) => `${section}:${name}`;

const CATALOGUE_FILES: [string, CatalogueName][] = [
  ['LowActions.csv', 'LowActions'], ['Variables.csv', 'Variables'], ['Speech.csv', 'Speech'], ['Animations.csv', 'Animations'],
];

export function catalogueOfFile(file: string): CatalogueName | null {
  const base = file.split('/').pop() ?? '';
  return CATALOGUE_FILES.find(([f]) => f === base)?.[1] ?? null;
}

export function diagnosticTarget(model: UseCase, d: Pick<Diagnostic, 'code' | 'element' | 'file'>): DiagnosticTarget | null {
  const element = d.element ?? '';
  // A catalogue entry (an unused command, variable, speech type or animation): its row.
  const catalogue = catalogueOfFile(d.file ?? '');
  if (catalogue && element) return { kind: 'catalogue', catalogue, name: element };
  if (!element) return null;
  if ((model.states ?? []).some((s) => s.id === element)) return { kind: 'state', id: element };
  if ((model.actions ?? []).some((a) => a.id === element)) return { kind: 'edge', id: element };
  if (element === 'rules.low_to_high') return { kind: 'sidebar', section: 'low-to-high', name: '' };
  // A high-to-low rule is written at its action's arrow: the first arrow of that name.
  const named = (model.actions ?? []).find((a) => a.name === element);
  if (named && /rule|rules\./.test(d.code)) return { kind: 'edge', id: named.id };
  const isEvent = (model.events ?? []).some((e) => e.predicate === element);
  if (isEvent && /event|checkpoint/.test(d.code)) return { kind: 'sidebar', section: 'event', name: element };
  if ((model.problems ?? []).some((p) => p.name === element)) return { kind: 'problem', name: element };
  if ((model.predicates ?? []).some((p) => p.name === element)) return { kind: 'sidebar', section: 'predicate', name: element };
  if (isEvent) return { kind: 'sidebar', section: 'event', name: element };
  if ((model.functions ?? []).some((f) => f.name === element)) return { kind: 'sidebar', section: 'function', name: element };
  if ((model.objects ?? []).some((o) => o.name === element)) return { kind: 'sidebar', section: 'object', name: element };
  if ((model.types ?? []).some((t) => t.name === element)) return { kind: 'sidebar', section: 'type', name: element };
  if (named) return { kind: 'edge', id: named.id };
  return null;
}

// The row of a catalogue table an entry's name points at: the first row whose
// name or id is it, else the first whose type is it (a speech type); -1 if none.
export function catalogueRowOf(columns: string[], rows: string[][], name: string): number {
  for (const key of [['name', 'id'], ['type']]) {
    const indexes = columns.map((c, i) => (key.includes(c.trim()) ? i : -1)).filter((i) => i >= 0);
    const row = rows.findIndex((r) => indexes.some((i) => r[i]?.trim() === name));
    if (row >= 0) return row;
  }
  return -1;
}

const SECTION_WORDS: Record<SidebarKind, string> = {
  type: 'type', object: 'object', predicate: 'predicate', function: 'number', event: 'interruption', 'low-to-high': 'the low-to-high rules',
};

// What a diagnostic is about, in the words of the screen (boxes and arrows by
// their labels, never an internal id): shown beside its message.
export function targetWords(model: UseCase, d: Pick<Diagnostic, 'code' | 'element' | 'file'>): string {
  const target = diagnosticTarget(model, d);
  if (!target) return d.element ?? '';
  switch (target.kind) {
    case 'state':
    case 'edge': return elementWords(model, target.id);
    case 'problem': return `problem ${target.name}`;
    case 'catalogue': return `${target.catalogue}.csv: ${target.name}`;
    case 'sidebar': return target.section === 'low-to-high' ? SECTION_WORDS[target.section] : `${SECTION_WORDS[target.section]} ${target.name}`;
  }
}
