import { describe, expect, it } from 'vitest';
import { argumentProblem, catalogues, comparisonsFor, eventRule, newVariant, rulesRaising, suggestedLows, defaultArgument, expressionOf, move, newCall, newRule, splice, templateOf, type Context } from './rules';

const cats = catalogues([
  { name: 'LowActions.csv', rows: [['name', 'parameters', 'description'], ['move', 'point', ''], ['say', 'speech', ''], ['print', 'text', ''], ['playSound', '', '']] },
  { name: 'Speech.csv', rows: [['id', 'type', 'text'], ['menu_1', 'menu', 'Lunch'], ['rest_1', 'rest', 'Bye']] },
  { name: 'Animations.csv', rows: [['name', 'description'], ['wave', '']] },
]);
const context: Context = {
  catalogues: cats,
  parameters: [{ name: '?point1', type: 'point', object: 'charging_base' }, { name: '?point2', type: 'point', object: 'hall' }],
  objects: [{ name: 'charging_base', type: 'point' }, { name: 'hall', type: 'point' }, { name: 'ana', type: 'patient' }],
  isSubtype: (t, a) => t === a || a === 'object',
};

describe('rule editor logic', () => {
  it('suggests the commands of the same verb that the action can fill, and the speech its name holds', () => {
    const robot = catalogues([
      { name: 'LowActions.csv', rows: [['name', 'parameters', 'description'], ['print', 'text', ''], ['say', 'speech', ''], ['detect_person', '', ''],
        ['identify_person', 'patient', ''], ['call_staff', 'text', ''], ['start_videocall', 'patient', '']] },
      { name: 'Speech.csv', rows: [['id', 'type', 'text'], ['call_patient_1', 'call_patient', 'Hello'], ['bye_1', 'bye', 'Bye']] },
    ]);
    const patient: Context = { ...context, catalogues: robot, parameters: [{ name: '?point1', type: 'point', object: 'hall' }, { name: '?patient1', type: 'patient', object: 'ana' }] };
    const names = (action: string) => suggestedLows(action, patient).map((l) => `${l.name}(${l.args.map(templateOf).join(', ')})`);
    expect(names('detect_patient')).toEqual(['print(DETECT_PATIENT $patient1)', 'detect_person()']);
    expect(names('identify_patient')).toEqual(['print(IDENTIFY_PATIENT $patient1)', 'identify_person($patient1)']);
    // call_staff takes a text the action does not give: not suggested; the speech named in the action is.
    expect(names('call_patient')).toEqual(['print(CALL_PATIENT $patient1)', 'say(call_patient)']);
    expect(names('say_bye')).toEqual(['print(SAY_BYE $patient1)', 'say(bye)']);
    // A command of the action's own name wins over those of its verb.
    expect(names('start_videocall')).toEqual(['print(START_VIDEOCALL $patient1)', 'start_videocall($patient1)']);
  });
  it('reads the robot catalogues', () => {
    expect(cats.lowActions.map((l) => `${l.name}/${l.parameters.join(',')}`)).toEqual(['move/point', 'say/speech', 'print/text', 'playSound/']);
    expect(cats.speechTypes).toEqual(['menu', 'rest']);
  });
  it('turns "MOVE TO $point2" into Figure 11\'s terms and back', () => {
    const e = expressionOf('MOVE TO $point2', ['point1', 'point2']);
    expect(e).toEqual([{ kind: 'literal', text: 'MOVE TO ', quoted: true }, { kind: 'parameter', name: 'point2', sigil: '$' }]);
    expect(templateOf(e)).toBe('MOVE TO $point2');
    expect(expressionOf('$point10', ['point1', 'point10'])).toEqual([{ kind: 'parameter', name: 'point10', sigil: '$' }]);
  });
  it('type-checks arguments against the command\'s parameter type, with the reason', () => {
    expect(argumentProblem(expressionOf('$point2', ['point1', 'point2']), 'point', context)).toBeNull();
    expect(argumentProblem(expressionOf('ana', []), 'point', context)).toBe('ana is a patient, and this command wants a point');
    expect(argumentProblem(expressionOf('lunch', []), 'speech', context)).toMatch(/neither a speech type nor a speech id/);
    expect(argumentProblem(expressionOf('rest', []), 'speech', context)).toBeNull();
    expect(argumentProblem(expressionOf('jump', []), 'animation', context)).toMatch(/not an animation/);
    expect(argumentProblem(expressionOf('$nobody', []), 'text', context)).toBeNull();
  });
  it('starts a command with arguments that fit', () => {
    expect(newCall('move', 'move', context)).toEqual({ name: 'move', args: [[{ kind: 'parameter', name: 'point2', sigil: '$' }]] });
    expect(templateOf(defaultArgument('text', 'say_menu', context))).toBe('SAY_MENU $point2');
    expect(templateOf(defaultArgument('speech', 'say_menu', context))).toBe('menu');
    expect(newRule('move', context.parameters)).toEqual({ action: 'move', parameters: ['point1', 'point2'], conditions: [], lows: [] });
  });
  it('replaces one rule\'s bytes and keeps the others', () => {
    const block = '# mine\nHigh: a()\nLows: x()\nHigh: b()\nLows: y()\n';
    expect(splice(block, { start: 7, end: 27 }, 'High: a()\nLows: z()\n')).toBe('# mine\nHigh: a()\nLows: z()\nHigh: b()\nLows: y()\n');
    expect(splice('High: a()\nLows: x()', null, 'High: c()\n')).toBe('High: a()\nLows: x()\nHigh: c()\n');
  });
  it('reorders commands', () => {
    expect(move(['a', 'b', 'c'], 2, 0)).toEqual(['c', 'a', 'b']);
    expect(move(['a', 'b'], 0, 5)).toEqual(['a', 'b']);
  });
  it('links an event to the variable that raises it (Figure 8)', () => {
    const rule = eventRule('call_cancelled', 'true', 'call_cancelled', ['patient']);
    expect(rule.effects[0]).toEqual({ kind: 'add', name: 'call_cancelled', args: [{ kind: 'parameter', name: 'patient', sigil: '$' }], value: null, target: 'state_pddl' });
    expect(rulesRaising([rule], 'call_cancelled')).toEqual([rule]);
    expect(rulesRaising([rule], 'person_left')).toEqual([]);
    expect(comparisonsFor('bool')).toEqual(['is', 'is not']);
    expect(comparisonsFor('int')).toContain('<=');
  });
  it('starts a rule with Figure 11\'s commands and a variant as a copy for the first object', () => {
    expect(suggestedLows('move', context).map((l) => l.name)).toEqual(['print', 'move']);
    // No command named say_menu: say, of the same verb, with the speech type the name holds.
    expect(suggestedLows('say_menu', context).map((l) => templateOf(l.args[0] ?? []))).toEqual(['SAY_MENU $point2', 'menu']);
    expect(suggestedLows('say_menu', context).map((l) => l.name)).toEqual(['print', 'say']);
    const variant = newVariant({ ...newRule('move', context.parameters), lows: suggestedLows('move', context) }, context);
    expect(variant.conditions).toEqual([{ parameter: { name: 'point2', sigil: '$' }, negated: false, value: { text: 'charging_base', quoted: false } }]);
    expect(variant.lows.map((l) => l.name)).toEqual(['print', 'move']);
  });
});
