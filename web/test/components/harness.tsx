// A controlled editor as App.tsx holds one: the model lives in the parent, the
// editor gets it with an onChange, and each change comes back as the new model.
// The test reads every model onChange received, in order.
import { render } from '@testing-library/react';
import { useState, type ReactNode } from 'react';
import type { UseCase } from '../../src/model';

export function renderControlled(initial: UseCase, editor: (model: UseCase, onChange: (model: UseCase) => void) => ReactNode) {
  const changes: UseCase[] = [];
  function Parent() {
    const [model, setModel] = useState(initial);
    return <>{editor(model, (next) => { changes.push(next); setModel(next); })}</>;
  }
  const view = render(<Parent />);
  return { ...view, changes, latest: () => changes[changes.length - 1] };
}
