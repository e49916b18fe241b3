// @vitest-environment jsdom
// Rename, duplicate and delete a use case, against a real optio studio over a
// scratch project holding the examples: each action changes the project's
// files as said, unsaved edits are kept (saved first, or asked about), and the
// server's refusal is shown. Each test works on its own example file.
import { render, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { api } from '../../src/api';
import type { UseCase } from '../../src/model';
import { UseCaseActions } from '../../src/UseCaseActions';
import { example, withStudio } from './studio';

const studio = withStudio(['announcer', 'charge', 'reminder', 'search', 'videocall']);
// The rules of two models as the studio reads them, without their places in the text.
async function sameRules(a: UseCase, b: UseCase): Promise<boolean> {
  const read = async (m: UseCase) => {
    const { ok, rules } = await api.readRules(`${m.rules?.high_to_low ?? ''}${m.rules?.low_to_high ?? ''}`);
    expect(ok && rules.high_to_low.length > 0 && rules.low_to_high.length > 0).toBe(true);
    const strip = <T extends { start?: number; end?: number; text?: string }>(list: T[]) => list.map(({ start: _s, end: _e, text: _t, ...rest }) => rest);
    return JSON.stringify({ h: strip(rules.high_to_low), l: strip(rules.low_to_high) });
  };
  return (await read(a)) === (await read(b));
}
const file = (id: string) => join(studio.project, 'usecases', `${id}.yaml`);

async function renderActions(id: string, edit?: (model: UseCase) => UseCase) {
  const doc = await api.readUseCase(id);
  const model = edit ? edit(doc.model!) : doc.model!;
  const onOpen = vi.fn();
  const onError = vi.fn();
  render(<UseCaseActions id={id} revision={doc.revision} model={model} dirty={!!edit} onOpen={onOpen} onError={onError} />);
  const user = userEvent.setup();
  await user.click(screen.getByRole('button', { name: 'Rename, duplicate or delete this use case' }));
  return { user, onOpen, onError, panel: screen.getByRole('group', { name: 'This use case' }) };
}

describe('use case actions', () => {
  it('the menu button tells whether it is open; Escape closes it and gives the focus back', async () => {
    const { user, panel } = await renderActions('announcer');
    const toggle = screen.getByRole('button', { name: 'Rename, duplicate or delete this use case' });
    expect(toggle.getAttribute('aria-expanded')).toBe('true');
    expect(toggle.getAttribute('aria-controls')).toBe(panel.id);
    expect(within(panel).getByRole('button', { name: 'Rename' })).toHaveProperty('disabled', true);
    await user.click(within(panel).getByRole('textbox', { name: 'New name' }));
    await user.keyboard('{Escape}');
    expect(screen.queryByRole('group', { name: 'This use case' })).toBeNull();
    expect(toggle.getAttribute('aria-expanded')).toBe('false');
    expect(document.activeElement).toBe(toggle);
  });

  it('renames on Enter, saving the unsaved edits first; the file and its name follow', async () => {
    const { user, panel, onOpen, onError } = await renderActions('announcer', (m) => ({ ...m, description: 'Edited, not saved yet' }));
    await user.type(within(panel).getByRole('textbox', { name: 'New name' }), 'Lunch Announcer{Enter}');
    await expect.poll(() => onOpen.mock.calls).toEqual([['lunch_announcer']]);
    expect(onError).not.toHaveBeenCalled();
    expect(existsSync(file('announcer'))).toBe(false);
    const renamed = await api.readUseCase('lunch_announcer');
    expect(renamed.model).toMatchObject({ name: 'lunch_announcer', description: 'Edited, not saved yet' });
    expect(renamed.model!.rules).toEqual(example('announcer').rules);
  });

  it('duplicates under a new name and keeps the original', async () => {
    const { user, panel, onOpen } = await renderActions('reminder');
    await user.type(within(panel).getByRole('textbox', { name: 'New name' }), 'reminder copy');
    await user.click(within(panel).getByRole('button', { name: 'Duplicate' }));
    await expect.poll(() => onOpen.mock.calls).toEqual([['reminder_copy']]);
    expect(existsSync(file('reminder'))).toBe(true);
    const copy = (await api.readUseCase('reminder_copy')).model!;
    const original = (await api.readUseCase('reminder')).model!;
    expect({ ...copy, rules: undefined }).toEqual({ ...original, name: 'reminder_copy', rules: undefined });
    // The studio's writer prints the rules afresh (its layout, not the file's), so they are compared as read.
    expect(await sameRules(copy, original)).toBe(true);
  });

  it('deletes only once confirmed, and the question mentions the unsaved changes', async () => {
    const confirm = vi.spyOn(window, 'confirm').mockReturnValueOnce(false).mockReturnValueOnce(true);
    const { user, panel, onOpen } = await renderActions('search', (m) => ({ ...m, description: 'changed' }));
    await user.click(within(panel).getByRole('button', { name: 'Delete' }));
    expect(confirm).toHaveBeenLastCalledWith('Delete the use case search and your unsaved changes? Its file is removed.');
    expect(existsSync(file('search'))).toBe(true);
    expect(onOpen).not.toHaveBeenCalled();
    await user.click(within(panel).getByRole('button', { name: 'Delete' }));
    await expect.poll(() => onOpen.mock.calls).toEqual([['']]);
    expect(existsSync(file('search'))).toBe(false);
    confirm.mockRestore();
  });

  it('a name already taken is refused by the studio, and its reason shown; nothing moves', async () => {
    const { user, panel, onOpen, onError } = await renderActions('charge');
    await user.type(within(panel).getByRole('textbox', { name: 'New name' }), 'videocall{Enter}');
    await expect.poll(() => onError.mock.calls).toEqual([["a use case named 'videocall' already exists"]]);
    expect(onOpen).not.toHaveBeenCalled();
    expect(existsSync(file('charge'))).toBe(true);
    expect((await api.readUseCase('videocall')).model).toEqual(example('videocall'));
    // The panel stays open with the name, to be corrected.
    expect(within(panel).getByRole('textbox', { name: 'New name' })).toHaveProperty('value', 'videocall');
  });
});
