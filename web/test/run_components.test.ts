// @vitest-environment jsdom
// The run components in a DOM (jsdom): the injection controls fit each
// variable type, and the timeline seeks and moves with the keyboard.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { act, createElement } from 'react';
import { createRoot, type Root } from 'react-dom/client';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { parse } from 'yaml';
import { InjectControls } from '../src/InjectControls';
import type { UseCase } from '../src/model';
import { countAtSeq, edgeIndex, parseTrace, parseVariables, runView, type RunContext } from '../src/runs';
import type { RunSession } from '../src/runSession';
import { Timeline } from '../src/Timeline';

// jsdom replaces URL, which node:fs does not take: plain paths.
const here = dirname(fileURLToPath(import.meta.url));
const read = (path: string) => readFileSync(join(here, path), 'utf8');

(globalThis as { IS_REACT_ACT_ENVIRONMENT?: boolean }).IS_REACT_ACT_ENVIRONMENT = true;

let container: HTMLDivElement;
let root: Root;
beforeEach(() => {
  container = document.createElement('div');
  document.body.appendChild(container);
  root = createRoot(container);
});
afterEach(() => {
  act(() => root.unmount());
  container.remove();
});
const $ = (testid: string) => container.querySelector(`[data-testid="${testid}"]`) as HTMLElement | null;
const click = async (el: Element | null) => { await act(async () => { (el as HTMLElement).click(); }); };
// React listens for the native input event; set the value through the prototype setter.
const type = async (el: HTMLElement | null, value: string) => {
  await act(async () => {
    const input = el as HTMLInputElement;
    Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value')!.set!.call(input, value);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  });
};

const variables = parseVariables(read('../../examples/robots/clarc/Variables.csv'));

describe('injection controls', () => {
  const render = (props: Partial<Parameters<typeof InjectControls>[0]> = {}) => {
    const onInject = vi.fn(async () => null);
    act(() => root.render(createElement(InjectControls, { variables, values: { call_cancelled: 'false' }, commandRunning: true, disabled: false, onInject, ...props })));
    return onInject;
  };

  it('a bool is a switch that sets the other value', async () => {
    const onInject = render();
    const toggle = $('inject-call_cancelled')!;
    expect(toggle.getAttribute('role')).toBe('switch');
    expect(toggle.getAttribute('aria-checked')).toBe('false');
    await click(toggle);
    expect(onInject).toHaveBeenCalledWith({ variable: 'call_cancelled', value: true });
  });

  it('a number is checked before it is sent, and sent as a number', async () => {
    const onInject = render();
    const input = $('inject-battery_level') as HTMLInputElement;
    expect(input.type).toBe('number');
    await type(input, '4.5');
    await click($('inject-battery_level-set'));
    expect(onInject).not.toHaveBeenCalled();
    expect($('inject-battery_level-problem')?.textContent).toBe('expected a whole number, e.g. 42');
    expect(input.getAttribute('aria-invalid')).toBe('true');
    await type(input, '15');
    await click($('inject-battery_level-set'));
    expect(onInject).toHaveBeenCalledWith({ variable: 'battery_level', value: 15 });
  });

  it('an enum offers exactly its values; a string is free text', () => {
    render();
    const options = [...container.querySelectorAll('[data-testid="inject-robot_state"] option')].map((o) => o.getAttribute('value'));
    expect(options).toEqual(['', 'idle', 'moving', 'speaking', 'calling', 'charging']);
    expect(($('inject-current_location') as HTMLInputElement).type).toBe('text');
  });

  it('a server refusal is shown by its control', async () => {
    const onInject = vi.fn(async () => "variable 'call_cancelled': expected true or false");
    render({ onInject });
    await click($('inject-call_cancelled'));
    expect($('inject-call_cancelled-problem')?.getAttribute('role')).toBe('alert');
  });

  it('fail and hang need a running command', async () => {
    const onInject = render({ commandRunning: false });
    expect(($('inject-command-fail') as HTMLButtonElement).disabled).toBe(true);
    render({ commandRunning: true, onInject });
    await click($('inject-command-hang'));
    expect(onInject).toHaveBeenCalledWith({ command: 'hang' });
  });
});

describe('timeline', () => {
  const events = parseTrace(read('fixtures/runs/videocall-call-cancelled.jsonl'));
  const model = parse(read('../../examples/usecases/videocall.yaml')) as UseCase;
  const context: RunContext = {
    edges: edgeIndex(read('fixtures/runs/videocall-manifest.json')), model, problem: 'call',
  };
  const session = (cursor: number | null, seek = vi.fn()): RunSession => ({
    id: '1', info: null, events, cursor, view: runView(events, cursor ?? events.length, context), sim: null, connected: false,
    error: null, seek, control: vi.fn(), inject: vi.fn(), clearError: vi.fn(),
  });

  it('clicking the replan shows the run at that moment', async () => {
    const seek = vi.fn();
    act(() => root.render(createElement(Timeline, { session: session(null, seek) })));
    const replan = container.querySelector('li.replan button.entry');
    await click(replan);
    expect(seek).toHaveBeenCalledWith(countAtSeq(events, 54));
  });

  it('at a moment, only what happened until then', () => {
    act(() => root.render(createElement(Timeline, { session: session(countAtSeq(events, 54)) })));
    expect(container.querySelectorAll('li.replan')).toHaveLength(1);
    expect(container.querySelectorAll('li.goal')).toHaveLength(0);
    expect($('scrubber-position')?.textContent).toContain('replan');
    expect(container.querySelector('li.divergence [data-testid="divergence-facts"]')?.textContent).toBe('caused by +(call_cancelled patient01)');
  });

  it('⏮ jumps back to the previous replan or divergence', async () => {
    const seek = vi.fn();
    act(() => root.render(createElement(Timeline, { session: session(null, seek) })));
    await click($('seek-prev-notable'));
    expect(seek).toHaveBeenCalledWith(countAtSeq(events, 54));
  });

  it('the arrow keys move between entries, filters hide commands', async () => {
    act(() => root.render(createElement(Timeline, { session: session(null) })));
    const buttons = [...container.querySelectorAll<HTMLButtonElement>('button.entry')];
    buttons[0].focus();
    await act(async () => { buttons[0].dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowDown', bubbles: true })); });
    expect(document.activeElement).toBe(buttons[1]);
    await act(async () => { buttons[1].dispatchEvent(new KeyboardEvent('keydown', { key: 'End', bubbles: true })); });
    expect(document.activeElement).toBe(buttons[buttons.length - 1]);
    const commands = container.querySelectorAll('li.command').length;
    expect(commands).toBe(17);
    await click($('timeline-filter-commands'));
    expect(container.querySelectorAll('li.command')).toHaveLength(0);
    expect(container.querySelectorAll('li.divergence')).toHaveLength(1);
  });
});
