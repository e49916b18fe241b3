// The high-to-low editor of one action: its rules (the plain one and its
// variants, "when point2 is charging_base"), each a list of low-level commands
// picked from the robot's LowActions catalogue, with arguments from the
// action's parameters, constants, speech types and animations, type-checked.
// The rules are read and written by the server's rules library; an edit
// replaces the bytes of its own rule only, so hand-written text elsewhere in
// the block (comments, other rules, text that does not read) is kept.
import { useState } from 'react';
import { isSubtype, type CompiledParameter, type UseCase } from './model';
import {
  argumentProblem, commandNamed, expressionOf, move, newCall, newRule, newVariant, parametersChanged, sameAction, suggestedLows, templateOf, type Catalogues, type Context, type HighRule,
} from './rules';
import { useCatalogues, useRuleBlock } from './useRules';

interface Props {
  model: UseCase;
  action: string;
  parameters: readonly CompiledParameter[];
  added?: readonly string[];  // the facts the action's arrow makes true, as compiled: what a console line names
  onChange: (model: UseCase) => void;
}

export function HighToLowEditor({ model, action, parameters, added = [], onChange }: Props) {
  const { block, setBlock, stale, current, shown, error, save } = useRuleBlock(model, 'high_to_low', onChange);
  const cats = useCatalogues(model.robot);
  const [asText, setAsText] = useState(false);
  const context: Context = { catalogues: cats, parameters, objects: model.objects ?? [], isSubtype: (t, a) => isSubtype(model, t, a), changed: parametersChanged(parameters, added) };

  const head = `${action}(${parameters.map((p) => p.name.replace(/^\?/, '')).join(', ')})`;
  if (asText || (current && !current.ok)) {
    return (
      <div className="rules-editor" data-testid="h2l-editor">
        <h4>Translation rules (text)</h4>
        {current && !current.ok && (
          <p className="hint" data-testid="h2l-unreadable">The rules do not read as they are ({current.diagnostics[0]?.message}, line {current.diagnostics[0]?.line}): edit them as text; nothing is changed until they read.</p>
        )}
        <textarea data-testid="h2l-text" aria-label="High-to-low rules as text" rows={10} value={block} spellCheck={false} onChange={(e) => setBlock(e.target.value)} />
        {current?.ok && <button className="link" onClick={() => setAsText(false)}>Back to the editor</button>}
      </div>
    );
  }
  if (!shown || !shown.ok) return <p className="empty">Reading the rules…</p>;
  const rules = shown.rules.high_to_low.filter((r) => sameAction(r.action, action));
  const fits = (r: HighRule) => r.parameters.length === parameters.length;
  return (
    <fieldset className="rules-editor" data-testid="h2l-editor" disabled={stale} aria-busy={stale}>
      <h4>What the robot does for <code>{head}</code></h4>
      {rules.length === 0 && <p className="hint" data-testid="h2l-none">No rule yet: the robot would be sent nothing for {action}.</p>}
      {rules.map((rule, i) => (
        <RuleCard key={`${rule.start}-${i}`} index={i} rule={rule} context={context} action={action} fits={fits(rule)}
          onSave={(next) => void save(next, rule)} onDelete={() => void save(null, rule)} />
      ))}
      <div className="row">
        <button data-testid="h2l-add-rule" onClick={() => void (rules.length === 0
          ? save(newRule(action, parameters, suggestedLows(action, context)), null)
          : save(newVariant(rules[0], context), null, rules[rules.length - 1]))}>
          {rules.length === 0 ? 'Add a rule' : 'Add a variant'}
        </button>
        <button className="link" data-testid="h2l-as-text" onClick={() => setAsText(true)}>Edit as text</button>
      </div>
      {error && <p className="hint error" data-testid="h2l-error" role="alert">{error}</p>}
    </fieldset>
  );
}

interface CardProps {
  index: number;
  rule: HighRule;
  action: string;
  context: Context;
  fits: boolean;
  onSave: (rule: HighRule) => void;
  onDelete: () => void;
}

function RuleCard({ index, rule, action, context, fits, onSave, onDelete }: CardProps) {
  const [dragging, setDragging] = useState<number | null>(null);
  const { catalogues: cats } = context;
  const id = `h2l-rule-${index}`;
  const objects = context.objects;
  const setLows = (lows: HighRule['lows']) => onSave({ ...rule, lows });
  const setCondition = (i: number, change: Partial<HighRule['conditions'][number]>) =>
    onSave({ ...rule, conditions: rule.conditions.map((c, j) => (j === i ? { ...c, ...change } : c)) });
  return (
    <div className="rule-card" data-testid={id} role="group"
      aria-label={`Rule ${index + 1}: ${rule.conditions.length === 0 ? 'always' : `when ${rule.conditions.map((c) => `${c.parameter.name} ${c.negated ? 'is not' : 'is'} ${c.value.text}`).join(' and ')}`}`}>
      <div className="row">
        <b>{rule.conditions.length === 0 ? 'Always' : 'When'}</b>
        {rule.conditions.map((c, i) => (
          <span key={i} className="condition" data-testid={`${id}-condition-${i}`}>
            <select aria-label="parameter" value={c.parameter.name} onChange={(e) => setCondition(i, { parameter: { ...c.parameter, name: e.target.value } })}>
              {rule.parameters.map((p) => <option key={p} value={p}>{p}</option>)}
            </select>
            <select aria-label="is or is not" value={c.negated ? 'not' : 'is'} onChange={(e) => setCondition(i, { negated: e.target.value === 'not' })}>
              <option value="is">is</option><option value="not">is not</option>
            </select>
            <select aria-label="value" data-testid={`${id}-condition-${i}-value`} value={c.value.text} onChange={(e) => setCondition(i, { value: { text: e.target.value, quoted: false } })}>
              {!objects.some((o) => o.name === c.value.text) && <option value={c.value.text}>{c.value.text}</option>}
              {objects.map((o) => <option key={o.name} value={o.name}>{o.name}</option>)}
            </select>
            <button className="icon" title="Remove this condition" aria-label="Remove this condition" onClick={() => onSave({ ...rule, conditions: rule.conditions.filter((_, j) => j !== i) })}>×</button>
          </span>
        ))}
        <button className="link" data-testid={`${id}-add-condition`} aria-label="Add a condition" onClick={() => {
          const last = rule.parameters[rule.parameters.length - 1];
          if (last) onSave({ ...rule, conditions: [...rule.conditions, { parameter: { name: last, sigil: '$' }, negated: false, value: { text: objects[0]?.name ?? 'x', quoted: false } }] });
        }}>+ condition</button>
        <button className="icon danger" title="Delete this rule" aria-label="Delete this rule" data-testid={`${id}-delete`} onClick={onDelete}>🗑</button>
      </div>
      {!fits && <p className="hint">This rule names {rule.parameters.length} parameter(s); the action has {context.parameters.length}. Shown as written; the check reports it.</p>}
      <ol className="lows" data-testid={`${id}-lows`} aria-label="Commands sent to the robot, in order">
        {rule.lows.map((call, i) => {
          const low = cats.lowActions.find((l) => l.name === call.name);
          return (
            <li key={i} draggable data-testid={`${id}-low-${i}`}
              onDragStart={() => setDragging(i)} onDragOver={(e) => e.preventDefault()}
              onDrop={() => { if (dragging !== null) setLows(move(rule.lows, dragging, i)); setDragging(null); }}>
              <span className="grip" aria-hidden>⋮⋮</span>
              <code>{call.name}</code>
              {!low && <span className="hint error"> not a command of this robot</span>}
              {call.args.map((arg, j) => {
                const type = low?.parameters[j] ?? 'text';
                const problem = argumentProblem(arg, type, context);
                return (
                  <ArgumentInput key={j} testId={`${id}-low-${i}-arg-${j}`} label={`argument ${j + 1} of ${call.name}: a ${type}`} type={type} value={templateOf(arg)} problem={problem} context={context}
                    onCommit={(text) => setLows(rule.lows.map((c, k) => (k === i ? { ...c, args: c.args.map((a, m) => (m === j ? expressionOf(text, rule.parameters) : a)) } : c)))} />
                );
              })}
              <button className="icon" title="Move up" data-testid={`${id}-low-${i}-up`} aria-label={`Move ${call.name} up`} disabled={i === 0} onClick={() => setLows(move(rule.lows, i, i - 1))}>↑</button>
              <button className="icon" title="Move down" data-testid={`${id}-low-${i}-down`} aria-label={`Move ${call.name} down`} disabled={i === rule.lows.length - 1} onClick={() => setLows(move(rule.lows, i, i + 1))}>↓</button>
              <button className="icon" title="Remove" aria-label={`Remove ${call.name}`} data-testid={`${id}-low-${i}-remove`} onClick={() => setLows(rule.lows.filter((_, k) => k !== i))}>×</button>
            </li>
          );
        })}
      </ol>
      <div className="row">
        <select data-testid={`${id}-add-low`} aria-label="Add a command" value="" onChange={(e) => { if (e.target.value) setLows([...rule.lows, newCall(e.target.value, action, context)]); }}>
          <option value="">+ command…</option>
          {cats.lowActions.map((l) => <option key={l.name} value={l.name}>{l.name}({l.parameters.join(', ')}) — {l.description}</option>)}
        </select>
        <CommandByName testId={`${id}-add-low-name`} commands={cats.lowActions} onAdd={(name, argument) => {
          const call = newCall(name, action, context);
          setLows([...rule.lows, argument === null ? call : { ...call, args: call.args.map((a, i) => (i === 0 ? expressionOf(argument, rule.parameters) : a)) }]);
        }} />
      </div>
      <pre className="rule-preview" data-testid={`${id}-preview`} role="figure" aria-label="The rule as text">{rule.text?.trimEnd()}</pre>
    </div>
  );
}

// One argument: typed as text with $parameters ("MOVE TO $point2"), or picked
// from what fits the command's parameter type. Committed on Enter, blur or pick.
function ArgumentInput({ testId, label, type, value, problem, context, onCommit }: {
  testId: string; label: string; type: string; value: string; problem: string | null; context: Context; onCommit: (text: string) => void;
}) {
  const [draft, setDraft] = useState<string | null>(null);
  const params = context.parameters.map((p) => ({ name: p.name.replace(/^\?/, ''), type: p.type }));
  const choices = [
    ...params.filter((p) => context.isSubtype(p.type, type) || type === 'text' || type === 'speech').map((p) => `$${p.name}`),
    ...(type === 'speech' ? context.catalogues.speechTypes : []),
    ...(type === 'animation' ? context.catalogues.animations : []),
    ...context.objects.filter((o) => context.isSubtype(o.type, type)).map((o) => o.name),
  ];
  const listId = `${testId}-choices`;
  const commit = () => { if (draft !== null && draft !== value) onCommit(draft); setDraft(null); };
  return (
    <span className="argument">
      <input data-testid={testId} aria-label={label} list={listId} value={draft ?? value} className={problem ? 'error' : ''}
        aria-invalid={!!problem} aria-describedby={problem ? `${testId}-problem` : undefined}
        title={problem ?? `a ${type}`} onChange={(e) => setDraft(e.target.value)} onBlur={commit}
        onKeyDown={(e) => { if (e.key === 'Enter') commit(); if (e.key === 'Escape') setDraft(null); }} />
      <datalist id={listId}>{choices.map((c) => <option key={c} value={c} />)}</datalist>
      {problem && <small className="hint error" id={`${testId}-problem`} data-testid={`${testId}-problem`}>{problem}</small>}
    </span>
  );
}

// A command added by typing its name, or the start of it ("fin" for
// finish_videocall when no other command starts so), then, for a command that
// takes arguments, its first one as in its field ("say rest", "print MOVE TO
// $point2"), and Enter.
function CommandByName({ testId, commands, onAdd }: { testId: string; commands: Catalogues['lowActions']; onAdd: (name: string, argument: string | null) => void }) {
  const [text, setText] = useState('');
  const word = text.trim().split(/\s+/)[0] ?? '';
  const argument = text.trim().slice(word.length).trim();
  const found = commandNamed(commands.map((c) => c.name), word);
  const takes = commands.find((c) => c.name === found)?.parameters.length ?? 0;
  const fits = !!found && (argument === '' || takes > 0);
  const listId = `${testId}-names`;
  return (
    <span className="argument">
      <input data-testid={testId} aria-label="Add a command by name" placeholder="or type its name" list={listId} value={text}
        aria-invalid={text.trim() !== '' && !fits} title={fits ? `Enter adds ${found}${argument ? ` with ${argument}` : ''}` : 'a command of the robot, then its first argument'}
        onChange={(e) => setText(e.target.value)}
        onKeyDown={(e) => { if (e.key === 'Enter' && fits && found) { onAdd(found, argument === '' ? null : argument); setText(''); } if (e.key === 'Escape') setText(''); }} />
      <datalist id={listId}>{commands.map((c) => <option key={c.name} value={c.name} />)}</datalist>
    </span>
  );
}
