// A number entered through a form: function (and its objects), comparison or
// change, value. Used for a box's numeric conditions, an arrow's numeric
// changes, a problem's initial values and its metric (numbers.ts).
import { useState } from 'react';
import { numericProblem, numericText, numericWords, operatorWords, OPERATORS, type NumericKind } from './numbers';
import { isSubtype, type UseCase } from './model';

const GROUP_NAMES: Record<NumericKind, string> = { condition: 'A numeric condition', change: 'A numeric change', value: 'An initial value', metric: 'The metric' };

interface Props { model: UseCase; kind: NumericKind; testId: string; onAdd: (text: string) => void; addLabel?: string }

export function NumberForm({ model, kind, testId, onAdd, addLabel = 'Add' }: Props) {
  const functions = model.functions ?? [];
  const [fn, setFn] = useState('');
  const [op, setOp] = useState(OPERATORS[kind][0]);
  const [args, setArgs] = useState<string[]>([]);
  const [value, setValue] = useState('');
  if (functions.length === 0) return <p className="empty">Declare a number under <b>Functions</b> first (e.g. battery_level).</p>;
  const chosen = functions.find((f) => f.name === (fn || functions[0].name))!;
  const objectsFor = (type: string) => (model.objects ?? []).filter((o) => isSubtype(model, o.type, type));
  const entryArgs = chosen.parameters.map((t, i) => args[i] || objectsFor(t)[0]?.name || '');
  const entry = { op, fn: chosen.name, args: entryArgs, value };
  const problem = numericProblem(model, kind, entry);
  const add = () => { if (!problem) { onAdd(numericText(kind, entry)); setValue(''); } };
  return (
    <div className="number-form row" data-testid={testId} role="group" aria-label={GROUP_NAMES[kind]}>
      <select aria-label="number" data-testid={`${testId}-function`} value={chosen.name} onChange={(e) => { setFn(e.target.value); setArgs([]); }}>
        {functions.map((f) => <option key={f.name} value={f.name}>{f.name}</option>)}
      </select>
      {chosen.parameters.map((t, i) => (
        <select key={i} aria-label={`the ${t}`} data-testid={`${testId}-arg-${i}`} value={entryArgs[i]} onChange={(e) => setArgs(entryArgs.map((a, j) => (j === i ? e.target.value : a)))}>
          {objectsFor(t).map((o) => <option key={o.name} value={o.name}>{o.name}</option>)}
        </select>
      ))}
      {OPERATORS[kind].length > 1 && (
        <select aria-label="comparison" data-testid={`${testId}-op`} value={op} onChange={(e) => setOp(e.target.value)}>
          {OPERATORS[kind].map((o) => <option key={o} value={o}>{operatorWords(o)}</option>)}
        </select>
      )}
      {kind !== 'metric' && (
        <input aria-label="value" data-testid={`${testId}-value`} inputMode="decimal" placeholder="number" value={value} size={6}
          aria-invalid={!!problem && value !== ''} aria-describedby={problem && value !== '' ? `${testId}-problem` : undefined}
          onChange={(e) => setValue(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && add()} />
      )}
      <button data-testid={`${testId}-add`} disabled={!!problem} title={problem ?? ''} onClick={add}>{addLabel}</button>
      {problem && value !== '' && <small className="hint error" id={`${testId}-problem`} data-testid={`${testId}-problem`}>{problem}</small>}
    </div>
  );
}

export function NumberList({ items, testId, onRemove }: { items: string[]; testId: string; onRemove: (i: number) => void }) {
  if (items.length === 0) return null;
  return (
    <ul className="fact-list" data-testid={testId} aria-label="Numbers">
      {items.map((t, i) => (
        <li key={`${t}-${i}`} data-testid={`${testId}-item-${i}`}>
          <span title={t}>{numericWords(t)}</span> <code className="pddl">{t}</code>
          <button className="icon" aria-label={`Remove ${t}`} title="Remove" onClick={() => onRemove(i)}>×</button>
        </li>
      ))}
    </ul>
  );
}
