// Options: the use case's coloured groups of boxes and arrows (`options:` of
// docs/usecase-format.md). Each is named and coloured here; the selected box
// or arrow is put in or taken out of each with a tick, and a new option starts
// with it.
import { useState } from 'react';
import { addOption, removeOption, setInOption, updateOption, type UseCase } from './model';
import type { Selection } from './Canvas';

interface Props {
  model: UseCase;
  selection: Selection | null;
  onChange: (model: UseCase) => void;
}

export function OptionsEditor({ model, selection, onChange }: Props) {
  const [name, setName] = useState('');
  const options = model.options ?? [];
  const element = selection ? { kind: selection.kind, id: selection.id } : undefined;
  const what = selection?.kind === 'edge' ? 'this arrow' : 'this box';
  const holds = (o: (typeof options)[number]) => !!element && (element.kind === 'state' ? o.states ?? [] : o.actions ?? []).includes(element.id);
  const create = () => {
    if (!name.trim()) return;
    onChange(addOption(model, name, element).model);
    setName('');
  };
  return (
    <section data-testid="options-editor">
      <h3>Options (coloured groups)</h3>
      {options.length === 0 && <p className="empty">No option yet. An option groups the boxes and arrows of one way of doing things, in a colour.</p>}
      <ul className="options">
        {options.map((o, i) => (
          <li key={o.name} data-testid={`option-${i}`}>
            <input type="color" data-testid={`option-${i}-colour`} aria-label={`Colour of ${o.name}`} value={o.colour ?? '#1f77b4'}
              onChange={(e) => onChange(updateOption(model, o.name, { colour: e.target.value }))} />
            <OptionName name={o.name} testId={`option-${i}-name`} onRename={(next) => onChange(updateOption(model, o.name, { name: next }))} />
            <small>{(o.states ?? []).length} boxes, {(o.actions ?? []).length} arrows</small>
            {element && (
              <label className="check"><input type="checkbox" data-testid={`option-${i}-member`} checked={holds(o)}
                onChange={(e) => onChange(setInOption(model, o.name, element, e.target.checked))} /> {what}</label>
            )}
            <button className="icon" title="Delete this option (its boxes and arrows stay)" aria-label={`Delete the option ${o.name}`} data-testid={`option-${i}-delete`}
              onClick={() => onChange(removeOption(model, o.name))}>×</button>
          </li>
        ))}
      </ul>
      <div className="row">
        <input data-testid="option-new-name" aria-label="Name of a new option" placeholder={element ? `new option with ${what}` : 'new option, e.g. call cancelled'}
          value={name} onChange={(e) => setName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && create()} />
        <button data-testid="option-add" onClick={create}>Add</button>
      </div>
    </section>
  );
}

// The option's name, renamed on Enter or when the field is left (a taken or empty name is refused).
function OptionName({ name, testId, onRename }: { name: string; testId: string; onRename: (name: string) => void }) {
  const [draft, setDraft] = useState<string | null>(null);
  const commit = () => { if (draft !== null && draft !== name) onRename(draft); setDraft(null); };
  return (
    <input data-testid={testId} aria-label="Option name" value={draft ?? name} onChange={(e) => setDraft(e.target.value)} onBlur={commit}
      onKeyDown={(e) => { if (e.key === 'Enter') commit(); if (e.key === 'Escape') setDraft(null); }} />
  );
}
