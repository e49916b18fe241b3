// @vitest-environment jsdom
// The vocabulary in the sidebar, from an empty use case, against a real optio
// studio (the robot's catalogues): an object declared with its type in one
// entry (a new type declared with it), a predicate in one entry, as a call or
// in words, the declaration read back before Enter.
import { screen } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { describe, expect, it } from 'vitest';
import { emptyUseCase } from '../../src/model';
import { Sidebar } from '../../src/Sidebar';
import { renderControlled } from './harness';
import { withStudio } from './studio';

withStudio();

describe('vocabulary in one entry each', () => {
  it('declares objects with their types and predicates with their argument types', async () => {
    const user = userEvent.setup();
    const view = renderControlled(emptyUseCase('u', 'clarc'), (m, onChange) => <Sidebar model={m} robots={[]} onChange={onChange} />);
    const object = screen.getByRole('textbox', { name: 'New object' });
    await user.type(object, 'charging_base: point');
    expect(screen.getByText('declares charging_base, a point (a new type)')).toBeTruthy();
    await user.keyboard('{Enter}');
    expect(view.latest()!.types).toEqual([{ name: 'point' }]);
    // In words: the name joined, of the type chosen; a last word that is a type is the object's type.
    await user.type(object, 'hall call{Enter}');
    await user.type(object, 'patient01: patient{Enter}');
    await user.type(object, 'ana patient{Enter}');
    expect(view.latest()!.objects).toEqual([
      { name: 'charging_base', type: 'point' }, { name: 'hall_call', type: 'point' }, { name: 'patient01', type: 'patient' }, { name: 'ana', type: 'patient' }]);
    expect(view.latest()!.types).toEqual([{ name: 'point' }, { name: 'patient' }]);

    const predicate = screen.getByRole('textbox', { name: 'New predicate name' });
    await user.type(predicate, 'robot at point');
    expect(screen.getByText('declares robot_at(point)')).toBeTruthy();
    await user.keyboard('{Enter}');
    await user.type(predicate, 'in_hall(patient, point){Enter}');
    await user.type(predicate, 'robot_free{Enter}');
    // Its own field for the types still works as before: the name is taken as typed.
    await user.type(predicate, 'said');
    await user.type(screen.getByTestId('predicate-params'), 'point{Enter}');
    expect(view.latest()!.predicates).toEqual([
      { name: 'robot_at', parameters: ['point'] }, { name: 'in_hall', parameters: ['patient', 'point'] }, { name: 'robot_free', parameters: [] }, { name: 'said', parameters: ['point'] }]);
  });

  it('offers as an interruption what a box no arrow enters holds, and adds it in one click', async () => {
    const user = userEvent.setup();
    const model = {
      ...emptyUseCase('u', 'clarc'),
      types: [{ name: 'patient' }],
      objects: [{ name: 'ana', type: 'patient' }],
      predicates: [{ name: 'call_cancelled', parameters: ['patient'] }, { name: 'attended', parameters: ['patient'] }],
      states: [{ id: 'cancelled', facts: ['(call_cancelled ana)'] }, { id: 'after', facts: ['(attended ana)'] }],
      actions: [{ id: 'cancel', name: 'cancel_call', source: 'cancelled', target: 'after' }],
    };
    const view = renderControlled(model, (m, onChange) => <Sidebar model={m} robots={[]} onChange={onChange} />);
    const offered = screen.getByRole('group', { name: 'Suggested interruptions' });
    expect(offered.querySelectorAll('button').length).toBe(1);
    await user.click(screen.getByRole('button', { name: 'call_cancelled' }));
    expect(view.latest()!.events).toEqual([{ predicate: 'call_cancelled', recovery: 'handlers' }]);
    expect(screen.queryByRole('group', { name: 'Suggested interruptions' })).toBeNull();
  });
});
