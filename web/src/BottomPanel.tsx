// Under the canvas: diagnostics (updated while editing), the plan, and the
// generated PDDL and rules in read-only views.
import { lazy, Suspense, useState } from 'react';
import type { Diagnostic, PlanInfo, RefreshResult } from './api';

// CodeMirror loads when a PDDL or rules tab is first opened.
const CodeView = lazy(() => import('./CodeView').then((m) => ({ default: m.CodeView })));

export type Tab = 'diagnostics' | 'plan' | 'domain' | 'problem' | 'rules';

interface Props {
  tab: Tab;
  onTab: (tab: Tab) => void;
  result: RefreshResult | null;
  plan: PlanInfo | null;
  problem: string;
  busy: boolean;
  onDiagnostic: (d: Diagnostic) => void;
  onStep: (edge: string | null) => void;
  refreshes: number;
  // Element ids in messages become labels (conflicts.ts inWords).
  words?: (text: string) => string;
  // What a diagnostic is about, in words (diagnosticTarget.ts targetWords).
  about?: (d: Diagnostic) => string;
}

const STATUS_TEXT: Record<string, string> = {
  solved: 'Plan found',
  unsolvable: 'No plan exists: the goal cannot be reached from the start with these actions.',
  no_plan_found: 'No plan found in the time allowed.',
  time_limit: 'Planning took too long and was stopped.',
  'not-compiled': 'Fix the errors in the Problems tab first.',
  'no-problem': 'Add a start and a goal first.',
};

export function BottomPanel({ tab, onTab, result, plan, problem, busy, onDiagnostic, onStep, refreshes, words = (t) => t, about = (d) => d.element }: Props) {
  const [showNotes, setShowNotes] = useState(false);
  const rank = { error: 0, warning: 1, info: 2 } as const;
  const all = [...(result?.diagnostics ?? [])].sort((a, b) => rank[a.severity] - rank[b.severity]);
  const notes = all.filter((d) => d.severity === 'info').length;
  // Infos (such as catalogue entries no rule uses yet) are many: shown on request.
  const diagnostics = showNotes ? all : all.filter((d) => d.severity !== 'info');
  const errors = all.filter((d) => d.severity === 'error').length;
  const files = result?.files ?? [];
  const domain = files.find((f) => f.kind === 'domain')?.text ?? '';
  const problemFile = files.find((f) => f.kind === 'problem' && f.problem === problem) ?? files.find((f) => f.kind === 'problem');
  const rules = files.filter((f) => f.kind === 'rules').map((f) => `; ${f.name}\n${f.text}`).join('\n');
  const tabs: [Tab, string][] = [
    ['diagnostics', `Problems${all.length - notes ? ` (${all.length - notes})` : ''}`],
    ['plan', 'Plan'],
    ['domain', 'Domain (PDDL)'],
    ['problem', 'Problem (PDDL)'],
    ['rules', 'Rules'],
  ];
  return (
    <section className="bottom" data-testid="bottom-panel">
      <nav>
        {tabs.map(([t, label]) => (
          <button key={t} className={tab === t ? 'active' : ''} data-testid={`tab-${t}`} onClick={() => onTab(t)}>
            {label}{t === 'diagnostics' && errors > 0 && <span className="count">{errors}</span>}
          </button>
        ))}
        <span className="busy" data-testid="refresh-status" data-refreshes={refreshes}>{busy ? 'checking…' : result ? `checked in ${Math.round(result.time_ms)} ms` : ''}</span>
      </nav>
      <div className="tab-body">
        {tab === 'diagnostics' && notes > 0 && (
          <button className="link notes-toggle" data-testid="toggle-notes" onClick={() => setShowNotes(!showNotes)}>
            {showNotes ? 'Hide' : 'Show'} {notes} note{notes === 1 ? '' : 's'}
          </button>
        )}
        {tab === 'diagnostics' && (
          diagnostics.length === 0 ? (
            <p className="empty" data-testid="diagnostics-empty">{result ? 'No problems found. Press Plan to see what the robot would do.' : 'Nothing checked yet.'}</p>
          ) : (
            <ul className="diagnostics" data-testid="diagnostics">
              {diagnostics.map((d, i) => (
                <li key={i} className={d.severity} data-testid={`diagnostic-${i}`} data-element={d.element} data-code={d.code} onClick={() => onDiagnostic(d)}>
                  <span className="sev">{d.severity}</span> {words(d.message)}
                  {d.element && <small> — {about(d)}</small>}
                  {d.notes.map((n, j) => <div key={j} className="note">{words(n)}</div>)}
                </li>
              ))}
            </ul>
          )
        )}
        {tab === 'plan' && (
          !plan ? <p className="empty">Press <b>Plan</b> to let Optio find the actions that reach the goal.</p> : (
            <div data-testid="plan-panel">
              <p className={`plan-status ${plan.status}`} data-testid="plan-status">
                {STATUS_TEXT[plan.status] ?? plan.status}
                {plan.status === 'solved' && ` for “${plan.problem}”: ${plan.steps.length} steps, ${Math.round(plan.time_ms ?? 0)} ms`}
              </p>
              <ol className="plan" data-testid="plan-list" start={0}>
                {plan.steps.map((s) => (
                  <li key={s.index} data-testid={`plan-step-${s.index}`} data-edge={s.edge ?? ''} onClick={() => onStep(s.edge)}>
                    <code>{s.index}: {s.text}</code>
                  </li>
                ))}
              </ol>
            </div>
          )
        )}
        <Suspense fallback={<p className="empty" data-testid="code-loading">Loading the viewer…</p>}>
        {tab === 'domain' && <CodeView testId="code-domain" text={domain || '; the domain appears here once the use case compiles'} />}
        {tab === 'problem' && <CodeView testId="code-problem" text={problemFile?.text || '; the problem appears here once the use case compiles'} />}
        {tab === 'rules' && <CodeView testId="code-rules" text={rules || '; no translation rules yet'} />}
        </Suspense>
      </div>
    </section>
  );
}
