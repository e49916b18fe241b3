// Entries that save actions: a fact typed in words (the facts that match, a new
// predicate read from them), a predicate or an object declared in one entry,
// the console line named after what an action changes, and rules reused from
// another use case.
import { describe, expect, it } from 'vitest';
import { closePredicate, factsMatching, interruptionCandidates, newFactFromWords, readObject, readSignature, typedWords, type UseCase } from './model';
import { catalogues, commandNamed, defaultArgument, insertAfter, parametersChanged, reusedRules, templateOf, type Context, type HighRule } from './rules';

const model: UseCase = {
  name: 'u',
  types: [{ name: 'point' }, { name: 'patient' }],
  objects: [{ name: 'charging_base', type: 'point' }, { name: 'hall_announce', type: 'point' }, { name: 'hall_call', type: 'point' }, { name: 'ana', type: 'patient' }],
  predicates: [{ name: 'robot_at', parameters: ['point'] }, { name: 'in_hall', parameters: ['patient', 'point'] }, { name: 'robot_free', parameters: [] }],
  states: [{ id: 's', facts: ['(robot_at charging_base)'] }],
  actions: [],
};

describe('facts typed in words', () => {
  it('reads words, and leaves PDDL to the completion', () => {
    expect(typedWords('Robot at hall_c')).toEqual(['robot', 'at', 'hall', 'c']);
    expect(typedWords('(robot_at ')).toBeNull();
    expect(typedWords('  ')).toBeNull();
  });

  it('lists the facts whose words the typed words start, in order, the objects around first', () => {
    expect(factsMatching(model, 'robot at hall')).toEqual(['(robot_at hall_announce)', '(robot_at hall_call)']);
    expect(factsMatching(model, 'robot at hall', ['(robot_at hall_call)'])).toEqual(['(robot_at hall_call)', '(robot_at hall_announce)']);
    expect(factsMatching(model, 'ro at ca')).toEqual(['(robot_at hall_call)']);
    expect(factsMatching(model, 'in hall ana hall c')).toEqual(['(in_hall ana hall_call)']);
    expect(factsMatching(model, 'robot free')).toEqual(['(robot_free)']);
    // The first word is the predicate's: an object's word alone matches nothing.
    expect(factsMatching(model, 'hall')).toEqual(['(in_hall ana charging_base)', '(in_hall ana hall_announce)', '(in_hall ana hall_call)']);
    expect(factsMatching(model, 'charging')).toEqual([]);
  });

  it('leaves out the facts the list holds, and puts those written elsewhere before the others', () => {
    expect(factsMatching(model, 'robot at', [], ['(robot_at charging_base)'])).toEqual(['(robot_at hall_announce)', '(robot_at hall_call)']);
    const written = { ...model, problems: [{ name: 'p', goals: ['(robot_at hall_call)'] }] };
    expect(factsMatching(written, 'robot at', ['(robot_at charging_base)'], ['(robot_at charging_base)'])).toEqual(['(robot_at hall_call)', '(robot_at hall_announce)']);
  });

  it('reads a new predicate from the words before the objects, the longest object name first', () => {
    expect(newFactFromWords(model, 'sound played hall announce')).toEqual({ fact: '(sound_played hall_announce)', signature: { name: 'sound_played', parameters: ['point'] } });
    expect(newFactFromWords(model, 'met ana hall call')).toEqual({ fact: '(met ana hall_call)', signature: { name: 'met', parameters: ['patient', 'point'] } });
    expect(newFactFromWords(model, 'call cancelled')).toEqual({ fact: '(call_cancelled)', signature: { name: 'call_cancelled', parameters: [] } });
    // A declared predicate is not new; PDDL is not words.
    expect(newFactFromWords(model, 'robot at hall call')).toBeNull();
    expect(newFactFromWords(model, '(tv_on hall_call)')).toBeNull();
  });

  it('takes a new name close to a declared one with the same argument types for a typo', () => {
    expect(closePredicate(model, { name: 'robot_af', parameters: ['point'] })).toBe('robot_at');
    expect(closePredicate(model, { name: 'robot', parameters: ['point'] })).toBe('robot_at');
    expect(closePredicate(model, { name: 'sound_played', parameters: ['point'] })).toBeNull();
    // Close names of other arguments are two predicates.
    expect(closePredicate(model, { name: 'in_call', parameters: ['patient'] })).toBeNull();
    expect(closePredicate(model, { name: 'in_hal', parameters: ['patient', 'point'] })).toBe('in_hall');
  });
});

describe('declarations in one entry', () => {
  it('reads a predicate written as a call, with the new types it names', () => {
    expect(readSignature('robot_at(point)', ['point'])).toEqual({ signature: { name: 'robot_at', parameters: ['point'] }, types: [] });
    expect(readSignature('In hall (patient, point)', ['point'])).toEqual({ signature: { name: 'in_hall', parameters: ['patient', 'point'] }, types: ['patient'] });
    expect(readSignature('free()', [])).toEqual({ signature: { name: 'free', parameters: [] }, types: [] });
    expect(readSignature('bad name!(point)', ['point'])).toBeNull();
  });

  it('reads a predicate in words: the last words that are types are its arguments', () => {
    expect(readSignature('robot at point', ['point'])).toEqual({ signature: { name: 'robot_at', parameters: ['point'] }, types: [] });
    expect(readSignature('in_hall patient point', ['point', 'patient'])).toEqual({ signature: { name: 'in_hall', parameters: ['patient', 'point'] }, types: [] });
    expect(readSignature('robot_free', ['point'])).toEqual({ signature: { name: 'robot_free', parameters: [] }, types: [] });
    // A name is left: a lone type word names the predicate.
    expect(readSignature('point', ['point'])).toEqual({ signature: { name: 'point', parameters: [] }, types: [] });
  });

  it('reads an object with its type after a colon or as its last word, else of the type chosen', () => {
    expect(readObject('charging_base: point', [], undefined)).toEqual({ name: 'charging_base', type: 'point', newType: true });
    expect(readObject('patient01 patient', ['point', 'patient'], 'point')).toEqual({ name: 'patient01', type: 'patient', newType: false });
    expect(readObject('hall call', ['point'], 'point')).toEqual({ name: 'hall_call', type: 'point', newType: false });
    expect(readObject('hall', [], undefined)).toBeNull();
  });
});

describe('rules that need less retyping', () => {
  const context: Context = {
    catalogues: catalogues([{ name: 'LowActions.csv', rows: [['name', 'parameters', 'description'], ['print', 'text', '']] }]),
    parameters: [{ name: '?patient1', type: 'patient', object: 'ana' }, { name: '?point1', type: 'point', object: 'hall_call' }],
    objects: model.objects!,
    isSubtype: (t, a) => t === a,
  };

  it('names in the console line the parameters of the facts the action makes true', () => {
    expect(parametersChanged(context.parameters, ['(patient_detected ana)'])).toEqual(['patient1']);
    expect(templateOf(defaultArgument('text', 'detect_patient', { ...context, changed: ['patient1'] }))).toBe('DETECT_PATIENT $patient1');
    expect(templateOf(defaultArgument('text', 'meet', { ...context, changed: ['patient1', 'point1'] }))).toBe('MEET $patient1 $point1');
    // Nothing it makes true names a parameter: its last one, as before.
    expect(templateOf(defaultArgument('text', 'detect_patient', context))).toBe('DETECT_PATIENT $point1');
  });

  it('puts a variant on the lines after the rule it varies, every other byte kept', () => {
    const block = '# moves\nHigh: move(a)\nLows: move($a)\nHigh: say_menu(p)\nLows: say("menu")';
    const end = block.indexOf('\nHigh: say_menu');
    expect(insertAfter(block, { end }, 'High: move(a), $a is base\nLows: move($a)\n'))
      .toBe('# moves\nHigh: move(a)\nLows: move($a)\nHigh: move(a), $a is base\nLows: move($a)\nHigh: say_menu(p)\nLows: say("menu")');
    expect(insertAfter(block, { end: end + 1 }, 'X')).toBe(insertAfter(block, { end }, 'X\n'));
    // No place, or the last line without its newline: at the end.
    expect(insertAfter('A', null, 'B\n')).toBe('A\nB\n');
    expect(insertAfter('A', { end: 1 }, 'B\n')).toBe('A\nB\n');
  });

  it('finds a command by its name or the only one its start names', () => {
    const names = ['move', 'say', 'show_subtitles', 'show', 'finish_videocall', 'playSound', 'play_sound'];
    expect(commandNamed(names, 'fin')).toBe('finish_videocall');
    expect(commandNamed(names, 'SAY')).toBe('say');
    expect(commandNamed(names, 'show')).toBe('show');
    expect(commandNamed(names, 'playsound')).toBe('playSound');
    expect(commandNamed(names, 'play')).toBeNull();
    expect(commandNamed(names, 'dance')).toBeNull();
    expect(commandNamed(names, ' ')).toBeNull();
  });

  it('reuses the rules another use case has for an action of the same name and number of parameters', () => {
    const rule = (action: string, parameters: string[]): HighRule => ({ action, parameters, conditions: [], lows: [], start: 0, end: 10, text: 'x' });
    const elsewhere = [{ from: 'one', rules: [rule('move', ['a'])] }, { from: 'two', rules: [rule('MOVE', ['a', 'b']), rule('say', []), rule('move', ['c', 'd'])] }];
    expect(reusedRules('move', 2, elsewhere)).toEqual({ from: 'two', rules: [{ action: 'MOVE', parameters: ['a', 'b'], conditions: [], lows: [] }, { action: 'move', parameters: ['c', 'd'], conditions: [], lows: [] }] });
    expect(reusedRules('move', 3, elsewhere)).toBeNull();
  });
});

describe('interruptions suggested', () => {
  it('offers what a box no arrow enters holds and nothing drawn makes true', () => {
    const drawn: UseCase = {
      ...model,
      predicates: [...model.predicates!, { name: 'cancelled', parameters: ['patient'] }, { name: 'done', parameters: ['patient'] }],
      states: [
        { id: 'base', facts: ['(robot_at charging_base)', '(robot_free)'] },
        { id: 'hall', facts: ['(robot_at hall_call)'] },
        { id: 'cancel', facts: ['(cancelled ana)', '(robot_at hall_call)', '(not (robot_free))'] },
        { id: 'after', facts: ['(done ana)'] },
      ],
      actions: [{ id: 'go', name: 'move', source: 'base', target: 'hall' }, { id: 'stop', name: 'stop', source: 'cancel', target: 'after', add: ['(done ana)'] }],
    };
    // robot_at is a target's fact; base is not entered, and robot_free is made true by nothing drawn.
    expect(interruptionCandidates(drawn)).toEqual(['robot_free', 'cancelled']);
    // The start makes robot_free true; an event already is not offered again.
    const started = { ...drawn, problems: [{ name: 'p', initial: ['(robot_free)'] }], events: [] };
    expect(interruptionCandidates(started)).toEqual(['cancelled']);
    expect(interruptionCandidates({ ...started, events: [{ predicate: 'cancelled' }] })).toEqual([]);
  });
});
