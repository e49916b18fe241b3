// Rename, duplicate or delete the open use case (the API's rename, create and
// delete routes). Unsaved edits are never dropped silently: renaming and
// duplicating take the edited model along, deleting asks first.
import { useRef, useState } from 'react';
import { api, ApiError } from './api';
import { slug, type UseCase } from './model';

interface Props {
  id: string;
  revision: string;
  model: UseCase;
  dirty: boolean;
  onOpen: (id: string) => void;   // go to this use case
  onError: (text: string) => void;
}

export function UseCaseActions({ id, revision, model, dirty, onOpen, onError }: Props) {
  const [open, setOpen] = useState(false);
  const [name, setName] = useState('');
  const toggle = useRef<HTMLButtonElement>(null);
  const target = slug(name);
  const run = async (what: () => Promise<unknown>, then: string) => {
    try {
      await what();
      setOpen(false);
      setName('');
      onOpen(then);
    } catch (e) {
      onError(e instanceof ApiError ? e.message : 'the use case could not be changed');
    }
  };
  const rename = () => run(async () => {
    // Save the edits first, then rename the file, so both survive.
    if (dirty) await api.saveUseCase(id, revision, model);
    await api.renameUseCase(id, target);
    const doc = await api.readUseCase(target);
    if (doc.model && doc.model.name !== target) await api.saveUseCase(target, doc.revision, { ...doc.model, name: target });
  }, target);
  const duplicate = () => run(() => api.createUseCase(target, { ...model, name: target }), target);
  const remove = () => {
    if (!window.confirm(`Delete the use case ${id}${dirty ? ' and your unsaved changes' : ''}? Its file is removed.`)) return;
    void run(() => api.deleteUseCase(id, revision), '');
  };
  return (
    <span className="usecase-actions">
      <button ref={toggle} data-testid="usecase-actions" aria-expanded={open} aria-controls="usecase-actions-panel" aria-label="Rename, duplicate or delete this use case"
        title="Rename, duplicate or delete this use case" onClick={() => setOpen(!open)}>⋯</button>
      {open && (
        // Escape closes the panel and gives the focus back to its button.
        <span className="usecase-actions-panel" id="usecase-actions-panel" role="group" aria-label="This use case"
          onKeyDown={(e) => { if (e.key === 'Escape') { setOpen(false); toggle.current?.focus(); } }}>
          <input data-testid="usecase-new-name" aria-label="New name" placeholder="new name" value={name} onChange={(e) => setName(e.target.value)}
            onKeyDown={(e) => { if (e.key === 'Enter' && name.trim()) void rename(); }} />
          <button data-testid="usecase-rename" disabled={!name.trim() || target === id} onClick={() => void rename()}>Rename</button>
          <button data-testid="usecase-duplicate" disabled={!name.trim() || target === id} onClick={() => void duplicate()}>Duplicate</button>
          <button data-testid="usecase-delete" className="danger" onClick={remove}>Delete</button>
        </span>
      )}
    </span>
  );
}
