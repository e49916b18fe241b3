// @vitest-environment jsdom
// The actions without a rule, on the videocall example with its rules taken out,
// in a project that holds the announcer (same robot) with its Figure 11 rules,
// against a real optio studio: one click writes a rule for every action, the
// announcer's for `move` (same name, same number of parameters), the suggested
// commands for the others, and the warning goes once the rules compile.
import { screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { describe, expect, it } from 'vitest';
import { api } from '../../src/api';
import { actionsWithoutRule, MissingRules } from '../../src/MissingRules';
import type { UseCase } from '../../src/model';
import { renderControlled } from './harness';
import { compile, example, withStudio } from './studio';

withStudio(['announcer']);

describe('actions without a rule', () => {
  it('writes the announcer\'s move rules and the suggested ones for the rest, in one click', async () => {
    const user = userEvent.setup();
    const bare: UseCase = { ...example('videocall'), name: 'my_videocall', rules: undefined };
    const { compiled } = await compile(bare.name, bare);
    expect(actionsWithoutRule(bare, compiled).map((m) => m.action)).toEqual(
      ['move', 'call_patient', 'detect_patient', 'identify_patient', 'start_videocall', 'finish_videocall', 'say_bye', 'cancel_call']);
    const view = renderControlled(bare, (m, onChange) => <MissingRules model={m} compiled={compiled} onChange={onChange} />);
    const panel = screen.getByRole('region', { name: 'Actions without a rule' });
    expect(within(panel).getByText(/No rule tells the robot/).textContent).toContain('move, call_patient, detect_patient');
    const write = within(panel).getByRole('button', { name: 'Write the suggested rules (8)' });
    await expect.poll(() => (write as HTMLButtonElement).disabled).toBe(false);  // once the robot's catalogues are read
    await user.click(write);
    await expect.poll(() => view.latest()?.rules?.high_to_low ?? '').toContain('detect_person()');
    const read = await api.readRules(view.latest()!.rules!.high_to_low!);
    expect(read.ok).toBe(true);
    const byAction = (a: string) => read.rules.high_to_low.filter((r) => r.action === a).map((r) => r.text?.trim());
    // The announcer's two move rules, its variant for the base included.
    expect(byAction('move')).toEqual([
      'High: move(point1, point2)\nLows: print("MOVE TO " + $point2)\n        move($point2)',
      'High: move(point1, point2), $point2 is charging_base\nLows: print("MOVE TO " + $point2)\n        say("rest")\n        move($point2)',
    ]);
    // Suggested: the console line names what the action makes true (the patient detected, not the room).
    expect(byAction('detect_patient')[0]).toContain('print("DETECT_PATIENT " + $patient1)');
    expect(byAction('identify_patient')[0]).toContain('identify_person($patient1)');
    // Every action now has a rule: the studio no longer flags one.
    const after = await compile(bare.name, view.latest()!);
    expect(actionsWithoutRule(view.latest()!, after.compiled)).toEqual([]);
  });
});
