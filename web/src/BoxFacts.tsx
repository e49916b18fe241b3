// The facts of the selected box, each with its objects as lists of the objects
// that fit: a box drawn as a copy of the one before changes "the robot is at
// the base" into "the robot is at the hall" with one pick, not a remove and a new fact.
import { isSubtype, parseFact, withArgument, type UseCase } from './model';

interface Props {
  model: UseCase;
  facts: string[];
  testId: string;
  label?: string;  // the list's accessible name
  onChange: (facts: string[]) => void;
}

export function BoxFacts({ model, facts, testId, label = 'Facts', onChange }: Props) {
  if (facts.length === 0) return <p className="empty">No facts yet.</p>;
  const fitting = (predicate: string, i: number) => {
    const type = (model.predicates ?? []).find((p) => p.name === predicate)?.parameters[i];
    return (model.objects ?? []).filter((o) => !type || isSubtype(model, o.type, type)).map((o) => o.name);
  };
  return (
    <ul className="fact-list box-facts" data-testid={testId} aria-label={label}>
      {facts.map((f, i) => {
        const fact = parseFact(f);
        return (
          <li key={`${f}-${i}`} data-testid={`${testId}-item-${i}`}>
            {!fact ? <code>{f}</code> : (
              <code>
                ({fact.negated && 'not ('}{fact.predicate}
                {fact.args.map((a, j) => {
                  const choices = fitting(fact.predicate, j);
                  return (
                    <select key={j} className="fact-arg" data-testid={`${testId}-${i}-arg-${j}`} aria-label={`${fact.predicate}: argument ${j + 1}`} value={a}
                      onChange={(e) => { const next = withArgument(f, j, e.target.value); if (!facts.includes(next)) onChange(facts.map((x, k) => (k === i ? next : x))); }}>
                      {!choices.includes(a) && <option value={a}>{a}</option>}
                      {choices.map((o) => <option key={o} value={o}>{o}</option>)}
                    </select>
                  );
                })}){fact.negated && ')'}
              </code>
            )}
            <button className="icon" title="Remove this fact" aria-label={`Remove ${f}`} data-testid={`${testId}-remove-${i}`} onClick={() => onChange(facts.filter((_, j) => j !== i))}>×</button>
          </li>
        );
      })}
    </ul>
  );
}
