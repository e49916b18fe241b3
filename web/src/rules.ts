// The translation rules as the editors hold them: the JSON form the server's
// rules library reads and writes (POST /api/rules/read and /write, docs/api.md),
// and pure helpers over it. The rule grammar itself is never parsed here.
import type { CompiledParameter } from './model';

export interface Ref { name: string; sigil?: string }
export interface Literal { text: string; quoted: boolean }
export type Term = ({ kind: 'literal' } & Literal) | ({ kind: 'parameter' } & Ref);
export type Expression = Term[];
export interface LowCall { name: string; args: Expression[] }
export interface ParameterCondition { parameter: Ref; negated: boolean; value: Literal }
export interface HighRule { action: string; parameters: string[]; conditions: ParameterCondition[]; lows: LowCall[]; start?: number; end?: number; text?: string }
export type Argument = { kind: 'constant'; text: string } | ({ kind: 'parameter' } & Ref);
export interface VariableCondition { variable: Ref; comparison: string; value: Literal }
export interface Effect { kind: 'add' | 'del' | 'set' | 'increase' | 'decrease'; name: string; args: Argument[]; value: Argument | null; target: string | null }
export interface LowRule { conditions: VariableCondition[]; effects: Effect[]; start?: number; end?: number; text?: string }
export interface RuleSetJson { high_to_low: HighRule[]; low_to_high: LowRule[] }
export interface ReadRules { ok: boolean; rules: RuleSetJson; diagnostics: { code: string; message: string; line: number; column: number }[] }

// One robot catalogue row set: LowActions.csv (name, parameters), Speech.csv, Animations.csv, Variables.csv.
export interface Catalogues {
  lowActions: { name: string; parameters: string[]; description: string }[];
  speechTypes: string[];
  speechIds: string[];
  animations: string[];
  variables: { name: string; type: string; values: string[]; description: string }[];
}

export function catalogues(files: { name: string; rows: string[][] }[]): Catalogues {
  const table = (name: string) => {
    const rows = files.find((f) => f.name === name)?.rows ?? [];
    const head = rows[0] ?? [];
    return rows.slice(1).map((r) => Object.fromEntries(head.map((h, i) => [h.trim(), (r[i] ?? '').trim()])));
  };
  const speech = table('Speech.csv');
  return {
    lowActions: table('LowActions.csv').map((r) => ({
      name: r.name, parameters: (r.parameters ?? '').split(/[\s;|]+/).filter((p) => p.length > 0), description: r.description ?? '',
    })),
    speechTypes: [...new Set(speech.map((r) => r.type).filter(Boolean))],
    speechIds: speech.map((r) => r.id).filter(Boolean),
    animations: table('Animations.csv').map((r) => r.name).filter(Boolean),
    variables: table('Variables.csv').map((r) => ({
      name: r.name, type: r.type ?? 'string', values: (r.values ?? '').split(/[\s;|]+/).filter(Boolean), description: r.description ?? '',
    })),
  };
}

// "MOVE TO $point2" <-> [literal "MOVE TO ", parameter point2]: how an argument is typed in the editor.
export function templateOf(expression: Expression): string {
  return expression.map((t) => (t.kind === 'parameter' ? `$${t.name}` : t.text)).join('');
}

export function expressionOf(template: string, parameters: readonly string[]): Expression {
  const out: Expression = [];
  const names = [...parameters].sort((a, b) => b.length - a.length);
  let literal = '';
  for (let i = 0; i < template.length;) {
    const name = template[i] === '$' ? names.find((n) => template.startsWith(n, i + 1)) : undefined;
    if (name) {
      if (literal) out.push({ kind: 'literal', text: literal, quoted: true });
      literal = '';
      out.push({ kind: 'parameter', name, sigil: '$' });
      i += name.length + 1;
    } else {
      literal += template[i];
      i += 1;
    }
  }
  if (literal || out.length === 0) out.push({ kind: 'literal', text: literal, quoted: true });
  return out;
}

export interface Context {
  catalogues: Catalogues;
  parameters: readonly CompiledParameter[];  // the compiled action's, in order
  objects: readonly { name: string; type: string }[];
  isSubtype: (type: string, ancestor: string) => boolean;
  // The parameters the facts the action makes true are about (parametersChanged); a console line names them.
  changed?: readonly string[];
}

// The parameters whose objects the facts an arrow adds mention ("(robot_at hall_announce)" -> point2 of move):
// what the action is about.
export function parametersChanged(parameters: readonly CompiledParameter[], added: readonly string[]): string[] {
  const objects = new Set(added.flatMap((f) => f.replace(/[()]/g, ' ').trim().split(/\s+/).slice(1)));
  return parameters.filter((p) => objects.has(p.object)).map((p) => p.name.replace(/^\?/, ''));
}

// What is wrong with an argument for a low-level parameter of type `type`, or null.
export function argumentProblem(expression: Expression, type: string, context: Context): string | null {
  const params = context.parameters.map((p) => ({ name: p.name.replace(/^\?/, ''), type: p.type }));
  for (const t of expression) {
    if (t.kind === 'parameter' && !params.some((p) => p.name === t.name)) return `$${t.name} is not a parameter of this action`;
  }
  if (expression.length !== 1) {
    return type === 'text' || type === 'speech' ? null : `a ${type} is one value, not text joined with +`;
  }
  const only = expression[0];
  const domainType = context.objects.some((o) => o.type === type) || params.some((p) => p.type === type);
  if (only.kind === 'parameter') {
    const p = params.find((x) => x.name === only.name)!;
    if (domainType && !context.isSubtype(p.type, type)) return `$${p.name} is a ${p.type}, and this command wants a ${type}`;
    return null;
  }
  if (type === 'speech' && !context.catalogues.speechTypes.includes(only.text) && !context.catalogues.speechIds.includes(only.text)) {
    return `'${only.text}' is neither a speech type nor a speech id of Speech.csv`;
  }
  if (type === 'animation' && !context.catalogues.animations.includes(only.text)) return `'${only.text}' is not an animation of Animations.csv`;
  if (domainType) {
    const object = context.objects.find((o) => o.name === only.text);
    if (!object) return `'${only.text}' is not an object`;
    if (!context.isSubtype(object.type, type)) return `${object.name} is a ${object.type}, and this command wants a ${type}`;
  }
  return null;
}

// The argument a new command starts with for a parameter of `type`.
export function defaultArgument(type: string, action: string, context: Context): Expression {
  const params = context.parameters.map((p) => ({ name: p.name.replace(/^\?/, ''), type: p.type }));
  // The last parameter of the type: a move's destination rather than its origin.
  const fitting = [...params].reverse().find((p) => context.isSubtype(p.type, type));
  if (fitting) return [{ kind: 'parameter', name: fitting.name, sigil: '$' }];
  if (type === 'speech' && context.catalogues.speechTypes.length) {
    const named = context.catalogues.speechTypes.find((s) => action.includes(s)) ?? context.catalogues.speechTypes[0];
    return [{ kind: 'literal', text: named, quoted: true }];
  }
  if (type === 'animation' && context.catalogues.animations.length) return [{ kind: 'literal', text: context.catalogues.animations[0], quoted: true }];
  if (type === 'text') {
    // As Figure 11 prints: the action in capitals, then what it is about (the parameters of
    // the facts it makes true), else its last argument.
    const about = params.filter((p) => context.changed?.includes(p.name));
    const named = about.length > 0 ? about : params.slice(-1);
    if (named.length === 0) return [{ kind: 'literal', text: action.toUpperCase(), quoted: true }];
    return named.flatMap((p, i): Expression => [{ kind: 'literal', text: i === 0 ? `${action.toUpperCase()} ` : ' ', quoted: true }, { kind: 'parameter', name: p.name, sigil: '$' }]);
  }
  return [{ kind: 'literal', text: '', quoted: true }];
}

// The command a typed name means: the one of that name (any case), else the only one it starts. Null if none or several.
export function commandNamed(names: readonly string[], text: string): string | null {
  const t = text.trim().toLowerCase();
  if (!t) return null;
  const exact = names.find((n) => n.toLowerCase() === t);
  if (exact) return exact;
  const starting = names.filter((n) => n.toLowerCase().startsWith(t));
  return starting.length === 1 ? starting[0] : null;
}

export function newCall(name: string, action: string, context: Context): LowCall {
  const low = context.catalogues.lowActions.find((l) => l.name === name);
  return { name, args: (low?.parameters ?? []).map((type) => defaultArgument(type, action, context)) };
}

// The head of a rule for an action: its compiled parameter names, in order.
export function newRule(action: string, parameters: readonly CompiledParameter[], lows: LowCall[] = []): HighRule {
  return { action, parameters: parameters.map((p) => p.name.replace(/^\?/, '')), conditions: [], lows };
}

// The commands a new rule starts with, as in Figure 11: a console line when the
// robot has `print`; then the robot's command of the same name when it has one,
// else its commands of the same verb whose arguments all come from the action
// (`detect_person()` for detect_patient, `identify_person($patient1)` for
// identify_patient, `say("menu")` for say_menu); and `say` of a Speech.csv type
// that the action's name holds (`say("call_patient")` for call_patient).
export function suggestedLows(action: string, context: Context): LowCall[] {
  const lows: LowCall[] = [];
  const catalogue = context.catalogues.lowActions;
  const has = (name: string) => catalogue.some((l) => l.name === name);
  const spoken = context.catalogues.speechTypes.find((s) => action.includes(s));
  if (has('print')) lows.push(newCall('print', action, context));
  if (has(action) && action !== 'print') lows.push(newCall(action, action, context));
  else {
    const verb = action.split('_')[0];
    const fillable = (type: string) => (type === 'speech' ? !!spoken : context.parameters.some((p) => context.isSubtype(p.type, type)));
    for (const low of catalogue) {
      if (low.name !== 'print' && low.name !== action && low.name.split('_')[0] === verb && low.parameters.every(fillable)) lows.push(newCall(low.name, action, context));
    }
  }
  if (spoken && has('say') && !lows.some((l) => l.name === 'say')) lows.push(newCall('say', action, context));
  return lows;
}

// A variant of `rule`: its commands, when the last parameter is the first object of its type.
export function newVariant(rule: HighRule, context: Context): HighRule {
  const last = rule.parameters[rule.parameters.length - 1];
  const type = context.parameters[rule.parameters.length - 1]?.type ?? '';
  const object = context.objects.find((o) => context.isSubtype(o.type, type)) ?? context.objects[0];
  const conditions = last && object ? [{ parameter: { name: last, sigil: '$' }, negated: false, value: { text: object.name, quoted: false } }] : [];
  return { action: rule.action, parameters: rule.parameters, conditions, lows: rule.lows };
}

export function sameAction(a: string, b: string): boolean {
  return a.toLowerCase() === b.toLowerCase();
}

export function move<T>(list: readonly T[], from: number, to: number): T[] {
  if (from === to || from < 0 || to < 0 || from >= list.length || to >= list.length) return [...list];
  const out = [...list];
  const [item] = out.splice(from, 1);
  out.splice(to, 0, item);
  return out;
}

// Replaces the bytes [start, end) of a rule block with a rule's new text (or
// appends it when the rule is new), leaving every other byte as it was.
export function splice(block: string, range: { start?: number; end?: number } | null, text: string): string {
  if (!range || range.start === undefined || range.end === undefined) {
    const base = block.length === 0 || block.endsWith('\n') ? block : `${block}\n`;
    return base + text;
  }
  return block.slice(0, range.start) + text + block.slice(range.end);
}

// Puts a new rule's text on the lines after a rule of the block (a variant beside
// the rule it varies, where a person reading the block looks for it),
// every other byte as it was; appended when `after` has no place.
export function insertAfter(block: string, after: { end?: number } | null, text: string): string {
  if (!after || after.end === undefined || after.end > block.length) return splice(block, null, text);
  let at = after.end;
  if (at > 0 && block[at - 1] !== '\n') {
    const eol = block.indexOf('\n', at);
    if (eol < 0) return splice(block, null, text);
    at = eol + 1;
  }
  return block.slice(0, at) + (text.endsWith('\n') ? text : `${text}\n`) + block.slice(at);
}

// The low-to-high rule that raises an event from a robot variable (Figure 8):
// If: $call_cancelled is true  add(call_cancelled $patient, state_pddl).
// Each argument of the event's predicate is the executor's binding of its type.
export function eventRule(variable: string, value: string, predicate: string, parameterTypes: readonly string[]): LowRule {
  return {
    conditions: [{ variable: { name: variable, sigil: '$' }, comparison: 'is', value: { text: value, quoted: false } }],
    effects: [{ kind: 'add', name: predicate, args: parameterTypes.map((t) => ({ kind: 'parameter', name: t, sigil: '$' })), value: null, target: 'state_pddl' }],
  };
}

// The rules that add an event's predicate: what links a variable to the event.
export function rulesRaising(rules: readonly LowRule[], predicate: string): LowRule[] {
  return rules.filter((r) => r.effects.some((e) => e.kind === 'add' && e.name === predicate));
}

// The comparisons a variable of this type allows (docs/rules.md, low to high).
export function comparisonsFor(type: string): string[] {
  return type === 'int' || type === 'float' ? ['is', 'is not', '<', '<=', '>', '>=', '==', '!='] : ['is', 'is not'];
}

// The rules another use case of the same robot has for an action of this name
// and number of parameters: the first of `elsewhere` that has some, without
// their places in that block. Null when none has.
export function reusedRules(action: string, arity: number, elsewhere: readonly { from: string; rules: readonly HighRule[] }[]): { from: string; rules: HighRule[] } | null {
  for (const e of elsewhere) {
    const rules = e.rules.filter((r) => sameAction(r.action, action) && r.parameters.length === arity);
    if (rules.length > 0) return { from: e.from, rules: rules.map(({ action: a, parameters, conditions, lows }) => ({ action: a, parameters, conditions, lows })) };
  }
  return null;
}
