// A box to type a fact: autocompletes predicates and objects, and offers to
// declare an unknown predicate on the spot with argument types inferred.
// Typed in words ("robot at hall"), it lists the whole facts that match and
// Enter adds the first; words naming a new predicate over known objects
// ("door open hall") declare it on Enter.
import { useState } from 'react';
import {
  closePredicate, declarePredicate, factProblem, factSuggestions, factsMatching, factWords, formatFact, isSubtype, newFactFromWords, normaliseFact,
  pickerDefaults, reusableFacts, typedWords, type Suggestion, type UseCase,
} from './model';

interface Props {
  model: UseCase;
  testId: string;
  placeholder?: string;
  label?: string;  // the input's accessible name
  // The facts around (the box being edited): the picker starts with their objects.
  around?: readonly string[];
  // The facts of the list this input adds to: facts written elsewhere and missing here are offered again.
  present?: readonly string[];
  onAdd: (fact: string, model: UseCase) => void;
}

// The first word is still being typed as a known predicate ("(ro" for robot_at):
// not yet the moment to offer declaring "ro()".
function stillTyping(model: UseCase, text: string): boolean {
  const words = text.replace(/^\s*\(?\s*(not\s+\(\s*)?/i, '').split(/\s+/).filter((w) => w.length > 0);
  return words.length === 1 && !text.endsWith(' ') && (model.predicates ?? []).some((p) => p.name.startsWith(words[0].toLowerCase()));
}

export function FactInput({ model, testId, placeholder, label = 'A fact', around, present, onAdd }: Props) {
  const [text, setText] = useState('');
  const [active, setActive] = useState(0);
  const [focused, setFocused] = useState(false);
  const words = typedWords(text);
  // In words: whole facts, each added as it is; else the PDDL completion of the word being typed.
  const suggestions: (Suggestion & { fact?: string })[] = words
    ? factsMatching(model, text, around, present).map((f) => ({ label: f, insert: f, detail: factWords(model, f), fact: f }))
    : text.trim().length > 0 ? factSuggestions(model, text).slice(0, 8) : [];
  const fresh = words && suggestions.length === 0 ? newFactFromWords(model, text) : null;
  const typo = fresh ? closePredicate(model, fresh.signature) : null;
  const problem = text.trim().length > 0 && !(words && suggestions.length > 0) && !fresh ? factProblem(model, text) : null;
  const complete = normaliseFact(text);

  const addFact = (fact: string, withModel: UseCase) => {
    onAdd(fact, withModel);
    setText('');
    setActive(0);
  };
  const add = (withModel: UseCase) => {
    const picked = suggestions[active]?.fact;
    if (picked) addFact(picked, withModel);
    else if (fresh) addFact(fresh.fact, declarePredicate(withModel, fresh.signature));
    else if (complete && !problem) addFact(complete, withModel);
  };

  const onKeyDown = (event: React.KeyboardEvent<HTMLInputElement>) => {
    if (event.key === 'ArrowDown') { setActive((a) => Math.min(a + 1, suggestions.length - 1)); event.preventDefault(); }
    else if (event.key === 'ArrowUp') { setActive((a) => Math.max(a - 1, 0)); event.preventDefault(); }
    // Tab completes; once the text is the completion, Tab leaves the field as usual (no keyboard trap).
    else if (event.key === 'Tab' && !event.shiftKey && suggestions.length > 0 && suggestions[active].insert !== text) { setText(suggestions[active].insert); setActive(0); event.preventDefault(); }
    else if (event.key === 'Enter') {
      event.preventDefault();
      // A new predicate close to a declared one is a typo until the person says otherwise (the button).
      if (suggestions[active]?.fact || (fresh && !typo)) add(model);
      else if (!problem && !fresh) add(model);
      else if (suggestions.length > 0 && text !== suggestions[active].insert) { setText(suggestions[active].insert); setActive(0); }
    } else if (event.key === 'Escape') setText('');
  };

  let hint: React.ReactNode = null;
  if (fresh) {
    const declared = `${fresh.signature.name}(${fresh.signature.parameters.join(', ')})`;
    hint = (
      <span data-testid={`${testId}-new-predicate`}>
        {typo ? <><b>{fresh.signature.name}</b> is new; did you mean <b>{typo}</b>?{' '}</> : <><b>{fresh.signature.name}</b> is new: Enter declares it.{' '}</>}
        <button data-testid="declare-predicate" className="link" onClick={() => add(model)}>Declare {declared} and add {fresh.fact}</button>
      </span>
    );
  } else if (problem?.kind === 'syntax') hint = <span>Write a fact as <code>(predicate object …)</code>, e.g. <code>(robot_at charging_base)</code>.</span>;
  else if (problem?.kind === 'unknown-object') hint = <span>There is no object called <b>{problem.object}</b> yet: add it under Objects first.</span>;
  else if (problem?.kind === 'wrong-type') hint = <span data-testid={`${testId}-wrong-type`}><b>{problem.object}</b> is a {problem.type}, and <b>{problem.predicate}</b> takes a {problem.expected} there.</span>;
  else if (problem?.kind === 'arity') hint = <span><b>{problem.predicate}</b> takes {problem.expected} argument(s), not {problem.got}.</span>;
  else if (problem?.kind === 'unknown-predicate' && stillTyping(model, text)) hint = null;
  else if (problem?.kind === 'unknown-predicate') {
    const inferred = problem.inferred;
    hint = inferred ? (
      <span>
        <b>{problem.predicate}</b> is new.{' '}
        <button
          data-testid="declare-predicate"
          className="link"
          onClick={() => { if (complete) addFact(complete, declarePredicate(model, inferred)); }}
        >
          Declare {inferred.name}({inferred.parameters.join(', ')}) and add the fact
        </button>
      </span>
    ) : <span><b>{problem.predicate}</b> is not a known predicate.</span>;
  }

  const listId = `${testId}-suggestions`;
  const open = focused && suggestions.length > 0;
  return (
    <div className="fact-input">
      <div className="row">
        <input
          data-testid={testId}
          role="combobox"
          aria-label={label}
          aria-autocomplete="list"
          aria-expanded={open}
          aria-controls={listId}
          aria-activedescendant={open ? `${listId}-${active}` : undefined}
          aria-invalid={hint !== null && problem !== null}
          aria-describedby={hint ? `${testId}-hint` : undefined}
          value={text}
          placeholder={placeholder ?? '(predicate object …)'}
          onChange={(e) => { setText(e.target.value); setActive(0); }}
          onKeyDown={onKeyDown}
          onFocus={() => setFocused(true)}
          onBlur={() => setTimeout(() => setFocused(false), 150)}
          spellCheck={false}
          autoComplete="off"
        />
        <button data-testid={`${testId}-add`} disabled={!suggestions[active]?.fact && !fresh && (!complete || problem !== null)} onClick={() => add(model)}>Add</button>
      </div>
      {open && (
        <ul className="suggestions" data-testid={listId} id={listId} role="listbox" aria-label="Suggestions">
          {suggestions.map((s, i) => (
            <li
              key={s.label}
              id={`${listId}-${i}`}
              role="option"
              aria-selected={i === active}
              className={i === active ? 'active' : ''}
              data-testid={`${testId}-suggestion-${s.label}`}
              onMouseDown={(e) => { e.preventDefault(); if (s.fact) addFact(s.fact, model); else { setText(s.insert); setActive(0); } }}
            >
              <span>{s.label}</span> <small>{s.detail}</small>
            </li>
          ))}
        </ul>
      )}
      {hint && <div className="hint" id={`${testId}-hint`} data-testid={`${testId}-hint`}>{hint}</div>}
      <FactPicker model={model} testId={`${testId}-pick`} label={`Pick ${label.charAt(0).toLowerCase()}${label.slice(1)}`} around={around} onAdd={(fact) => onAdd(fact, model)} />
      {present && <FactReuse model={model} testId={`${testId}-reuse`} present={present} around={around} onAdd={(fact) => onAdd(fact, model)} />}
    </div>
  );
}

// A fact without typing: a predicate, then for each of its arguments an
// object of the right type, from lists; the fact reads in words before it is added.
export function FactPicker({ model, testId, around, onAdd, label = 'Pick a fact' }: { model: UseCase; testId: string; around?: readonly string[]; onAdd: (fact: string) => void; label?: string }) {
  const [predicate, setPredicate] = useState('');
  const [args, setArgs] = useState<string[]>([]);
  const [negated, setNegated] = useState(false);
  const predicates = model.predicates ?? [];
  const chosen = predicates.find((p) => p.name === predicate);
  if (predicates.length === 0) return null;
  const fitting = (type: string) => (model.objects ?? []).filter((o) => isSubtype(model, o.type, type));
  const defaults = chosen ? pickerDefaults(model, chosen.name, around) : [];
  const values = chosen ? chosen.parameters.map((_, i) => args[i] || defaults[i] || '') : [];
  const fact = chosen && values.every((v) => v) ? formatFact({ predicate: chosen.name, args: values, negated }) : null;
  const pick = () => { if (fact) { onAdd(fact); setArgs([]); setNegated(false); } };
  return (
    // Enter on a list of the picker adds the fact, as the Add button does.
    <div className="row fact-picker" role="group" aria-label={label}
      onKeyDown={(e) => { if (e.key === 'Enter' && e.target instanceof HTMLSelectElement) { e.preventDefault(); pick(); } }}>
      <small>or pick:</small>
      <select data-testid={`${testId}-predicate`} aria-label="predicate" value={predicate} onChange={(e) => { setPredicate(e.target.value); setArgs([]); }}>
        <option value="">fact…</option>
        {predicates.map((p) => <option key={p.name} value={p.name}>{p.name}({p.parameters.join(', ')})</option>)}
      </select>
      {chosen?.parameters.map((t, i) => (
        <select key={i} data-testid={`${testId}-arg-${i}`} aria-label={`the ${t}`} value={values[i]} onChange={(e) => setArgs(values.map((v, j) => (j === i ? e.target.value : v)))}>
          {fitting(t).length === 0 && <option value="">no {t} yet</option>}
          {fitting(t).map((o) => <option key={o.name} value={o.name}>{o.name}</option>)}
        </select>
      ))}
      {chosen && <label className="check"><input type="checkbox" checked={negated} onChange={(e) => setNegated(e.target.checked)} /> not</label>}
      {fact && <small className="reading" data-testid={`${testId}-reading`}>{factWords(model, fact)}</small>}
      <button data-testid={`${testId}-add`} disabled={!fact} onClick={pick}>Add</button>
    </div>
  );
}

// Facts written elsewhere in the use case, each added here with one click.
function FactReuse({ model, testId, present, around, onAdd }: { model: UseCase; testId: string; present: readonly string[]; around?: readonly string[]; onAdd: (fact: string) => void }) {
  const facts = reusableFacts(model, present, around);
  if (facts.length === 0) return null;
  return (
    <div className="row fact-reuse" role="group" aria-label="Add a fact written elsewhere">
      <small>or again:</small>
      {facts.map((f) => (
        <button key={f} className="chip" data-testid={`${testId}-${f.replace(/[()]/g, '').trim().replace(/\s+/g, '-')}`} title={factWords(model, f)} onClick={() => onAdd(f)}>{f}</button>
      ))}
    </div>
  );
}

export function FactList({ facts, testId, onRemove, errorFacts, label = 'Facts' }: { facts: string[]; testId: string; onRemove: (i: number) => void; errorFacts?: Set<string>; label?: string }) {
  if (facts.length === 0) return <p className="empty">No facts yet.</p>;
  return (
    <ul className="fact-list" data-testid={testId} aria-label={label}>
      {facts.map((f, i) => (
        <li key={`${f}-${i}`} className={errorFacts?.has(f) ? 'error' : ''} data-testid={`${testId}-item-${i}`}>
          <code>{f}</code>
          <button className="icon" title="Remove this fact" aria-label={`Remove ${f}`} data-testid={`${testId}-remove-${i}`} onClick={() => onRemove(i)}>×</button>
        </li>
      ))}
    </ul>
  );
}
