// The low-to-high editor: per variable of the robot's Variables.csv, if/then
// rules (equal to a value, number comparisons) that add or delete facts and
// set or change functions; and, per interruption, the link to the variable
// that raises it, so an event declared in the sidebar is driven by the robot.
// Read and written by the server's rules library, one rule's bytes at a time.
import { useState } from 'react';
import { comparisonsFor, eventRule, rulesRaising, type Effect, type LowRule } from './rules';
import type { UseCase } from './model';
import { useCatalogues, useRuleBlock } from './useRules';

interface Props { model: UseCase; onChange: (model: UseCase) => void }

// Under an interruption: which variable raises it, with a one-click link.
export function EventLink({ model, predicate, onChange }: Props & { predicate: string }) {
  const { shown, stale, save, error } = useRuleBlock(model, 'low_to_high', onChange);
  const cats = useCatalogues(model.robot);
  const [variable, setVariable] = useState('');
  const raising = shown?.ok ? rulesRaising(shown.rules.low_to_high, predicate) : [];
  const signature = (model.predicates ?? []).find((p) => p.name === predicate);
  const bools = cats.variables.filter((v) => v.type === 'bool');
  const chosen = variable || (cats.variables.find((v) => v.name === predicate) ?? bools[0])?.name || '';
  if (raising.length > 0) {
    return (
      <div className="event-link" data-testid={`event-link-${predicate}`}>
        raised when {raising.map((r, i) => <code key={i}>{r.conditions.map((c) => `$${c.variable.name} ${c.comparison} ${c.value.text}`).join(' and ')}</code>)}
      </div>
    );
  }
  return (
    <fieldset className="event-link" disabled={stale} data-testid={`event-link-${predicate}`} aria-label={`What raises ${predicate}`}>
      <span className="hint">Not raised by the robot yet.</span>
      <select aria-label="The variable that raises it" data-testid={`event-variable-${predicate}`} value={chosen} onChange={(e) => setVariable(e.target.value)}>
        {cats.variables.map((v) => <option key={v.name} value={v.name}>${v.name} ({v.type})</option>)}
      </select>
      <button data-testid={`event-link-add-${predicate}`} disabled={!chosen || !signature}
        onClick={() => void save(eventRule(chosen, 'true', predicate, signature?.parameters ?? []), null)}>Raise it when this is true</button>
      {error && <p className="hint error" role="alert">{error}</p>}
    </fieldset>
  );
}

// Enter in a field committed on blur commits it too.
const enterCommits = (e: React.KeyboardEvent<HTMLInputElement>) => { if (e.key === 'Enter') e.currentTarget.blur(); };

// Every low-to-high rule, editable: conditions on variables and their effects.
export function LowToHighEditor({ model, onChange }: Props) {
  const { shown, stale, save, error, block, setBlock } = useRuleBlock(model, 'low_to_high', onChange);
  const cats = useCatalogues(model.robot);
  const [asText, setAsText] = useState(false);
  if (asText || (shown && !shown.ok)) {
    return (
      <div className="rules-editor" data-testid="l2h-editor">
        {shown && !shown.ok && <p className="hint">The rules do not read as they are ({shown.diagnostics[0]?.message}, line {shown.diagnostics[0]?.line}): edit them as text.</p>}
        <textarea data-testid="l2h-text" aria-label="Low-to-high rules as text" rows={6} value={block} spellCheck={false} onChange={(e) => setBlock(e.target.value)} />
        {shown?.ok && <button className="link" onClick={() => setAsText(false)}>Back to the editor</button>}
      </div>
    );
  }
  if (!shown) return <p className="empty">Reading the rules…</p>;
  const names = [...(model.predicates ?? []).map((p) => p.name), ...(model.functions ?? []).map((f) => f.name)];
  const rules = shown.rules.low_to_high;
  const variableType = (name: string) => cats.variables.find((v) => v.name === name)?.type ?? 'string';
  return (
    <fieldset className="rules-editor" data-testid="l2h-editor" disabled={stale}>
      {rules.map((rule, i) => {
        const put = (next: LowRule) => void save(next, rule);
        const setEffect = (j: number, change: Partial<Effect>) => put({ ...rule, effects: rule.effects.map((e, k) => (k === j ? { ...e, ...change } : e)) });
        return (
          <div className="rule-card" key={`${rule.start}-${i}`} data-testid={`l2h-rule-${i}`} role="group" aria-label={`Rule ${i + 1}`}>
            <div className="row"><b>If</b>
              {rule.conditions.map((c, j) => (
                <span className="condition" key={j}>
                  <select aria-label="variable" value={c.variable.name} onChange={(e) => put({ ...rule, conditions: rule.conditions.map((x, k) => (k === j ? { ...x, variable: { ...x.variable, name: e.target.value } } : x)) })}>
                    {!cats.variables.some((v) => v.name === c.variable.name) && <option value={c.variable.name}>{c.variable.name}</option>}
                    {cats.variables.map((v) => <option key={v.name} value={v.name}>${v.name}</option>)}
                  </select>
                  <select aria-label="comparison" value={c.comparison} onChange={(e) => put({ ...rule, conditions: rule.conditions.map((x, k) => (k === j ? { ...x, comparison: e.target.value } : x)) })}>
                    {comparisonsFor(variableType(c.variable.name)).map((o) => <option key={o} value={o}>{o}</option>)}
                  </select>
                  <input aria-label="value" defaultValue={c.value.text} onKeyDown={enterCommits} onBlur={(e) => { if (e.target.value !== c.value.text) put({ ...rule, conditions: rule.conditions.map((x, k) => (k === j ? { ...x, value: { text: e.target.value, quoted: false } } : x)) }); }} />
                </span>
              ))}
              <button className="icon danger" aria-label="Delete this rule" title="Delete this rule" onClick={() => void save(null, rule)}>🗑</button>
            </div>
            <ul aria-label="What it does">
              {rule.effects.map((e, j) => (
                <li key={j} className="row">
                  <select aria-label="what it does" value={e.kind} onChange={(ev) => setEffect(j, { kind: ev.target.value as Effect['kind'], value: ev.target.value === 'add' || ev.target.value === 'del' ? null : e.value ?? { kind: 'constant', text: '1' } })}>
                    <option value="add">add the fact</option><option value="del">delete the fact</option>
                    <option value="set">set the number</option><option value="increase">increase the number</option><option value="decrease">decrease the number</option>
                  </select>
                  <select aria-label="predicate or function" value={e.name} onChange={(ev) => setEffect(j, { name: ev.target.value })}>
                    {!names.includes(e.name) && <option value={e.name}>{e.name}</option>}
                    {names.map((n) => <option key={n} value={n}>{n}</option>)}
                  </select>
                  <code>{e.args.map((a) => (a.kind === 'parameter' ? `$${a.name}` : a.text)).join(' ')}</code>
                  {e.value && <input aria-label="by or to" onKeyDown={enterCommits} defaultValue={e.value.kind === 'parameter' ? `$${e.value.name}` : e.value.text}
                    onBlur={(ev) => { const t = ev.target.value.trim(); setEffect(j, { value: t.startsWith('$') ? { kind: 'parameter', name: t.slice(1), sigil: '$' } : { kind: 'constant', text: t } }); }} />}
                </li>
              ))}
            </ul>
            <pre className="rule-preview" role="figure" aria-label="The rule as text">{rule.text?.trimEnd()}</pre>
          </div>
        );
      })}
      {rules.length === 0 && <p className="empty">No rule yet: the robot's variables change nothing in the plan. Link an interruption to a variable above, or write rules as text.</p>}
      <button className="link" data-testid="l2h-as-text" onClick={() => setAsText(true)}>Edit as text</button>
      {error && <p className="hint error" role="alert">{error}</p>}
    </fieldset>
  );
}
