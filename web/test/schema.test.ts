// docs/schema/usecase.schema.json against the C++ reader (the reader is the
// truth): every shipped example validates; every corpus case rejected by the
// reader for a reason the schema can state (missing or unknown keys, wrong
// types, bad names, a negated fact where facts must hold) is rejected by the
// schema too; and the cases the reader reads but the validator rejects
// (unknown predicates, type cycles...) are not refused by the schema, which
// would otherwise stop an editor from opening a half-finished file.
// Runs in Node (fs), so it lives outside src/ and the browser type check.
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import Ajv2020 from 'ajv/dist/2020';
import { parse, parseDocument } from 'yaml';

const repo = new URL('../../', import.meta.url);
const schema = JSON.parse(readFileSync(new URL('docs/schema/usecase.schema.json', repo), 'utf8'));
const ajv = new Ajv2020({ allErrors: true, strict: true, allowUnionTypes: true });
const validate = ajv.compile(schema);

function yamlFiles(folder: string): { name: string; text: string }[] {
  const dir = new URL(folder, repo);
  return readdirSync(dir).filter((f) => f.endsWith('.yaml')).sort()
    .map((name) => ({ name, text: readFileSync(new URL(name, dir), 'utf8') }));
}

// The first line of each corpus case: "# expect: <code> <line:col> <element>".
function expectedCode(text: string): string {
  const match = /^# expect: (\S+)/.exec(text);
  if (!match) throw new Error('corpus case without "# expect:" line');
  return match[1];
}

function errors(value: unknown): string {
  validate(value);
  return ajv.errorsText(validate.errors, { separator: '\n' });
}

// Reader codes the schema expresses: the schema must refuse these files.
const SCHEMA_CODES = new Set(['usecase.empty', 'usecase.missing-key', 'usecase.unknown-key', 'usecase.wrong-type',
  'usecase.bad-name']);
// Refused by the YAML parser itself (duplicate keys, syntax), before any schema.
const YAML_CODES = new Set(['usecase.yaml-syntax', 'usecase.duplicate-key']);
// Inside a string the schema cannot parse (s-expressions, rule text): either answer is fine.
const FREE_CODES = new Set(['usecase.bad-expression', 'usecase.misplaced-rule']);

// usecase.bad-fact cases whose fault is a (not ...) where facts must hold: the
// schema states that rule; the other bad-fact cases are malformed s-expressions.
const NEGATED_FACT_CASES = new Set(['usecase_error_negated_initial.yaml']);

const examples = yamlFiles('examples/usecases/');
const corpus = [...yamlFiles('tests/usecase/usecases/'), ...yamlFiles('tests/compiler/usecases/')];

describe('use case JSON Schema', () => {
  it('finds the shipped examples and the corpus', () => {
    expect(examples.map((e) => e.name)).toEqual(
      ['announcer.yaml', 'charge.yaml', 'reminder.yaml', 'search.yaml', 'videocall-checkpoint-reachieve.yaml',
        'videocall-checkpoint.yaml', 'videocall-hospital.yaml', 'videocall.yaml']);
    expect(corpus.length).toBeGreaterThan(40);
  });

  for (const { name, text } of examples) {
    it(`accepts the example ${name}`, () => {
      const value = parse(text);
      expect(validate(value), errors(value)).toBe(true);
    });
  }

  for (const { name, text } of corpus) {
    const code = expectedCode(text);
    if (FREE_CODES.has(code)) continue;
    if (YAML_CODES.has(code)) {
      it(`${name}: the YAML parser refuses it (${code})`, () => {
        expect(parseDocument(text, { uniqueKeys: true }).errors.length).toBeGreaterThan(0);
      });
    } else if (SCHEMA_CODES.has(code) || NEGATED_FACT_CASES.has(name)) {
      it(`${name}: the schema refuses it (${code})`, () => {
        expect(validate(parse(text))).toBe(false);
      });
    } else if (code === 'usecase.bad-fact') {
      // A malformed s-expression: the schema checks only the fact's outer shape.
    } else {
      it(`${name}: the schema accepts it (the reader does; ${code} comes later)`, () => {
        const value = parse(text);
        expect(validate(value), errors(value)).toBe(true);
      });
    }
  }

  it('says where and what for a wrong type', () => {
    const value = parse('name: tiny\nrobot: clarc\nstates:\n  - id: a\n    checkpoint: maybe\n');
    expect(validate(value)).toBe(false);
    expect(validate.errors?.some((e) => e.instancePath === '/states/0/checkpoint')).toBe(true);
  });

  it('accepts what the reader accepts: empty sections, yes/no, quoted numbers', () => {
    const value = parse([
      'name: tiny', 'robot: clarc', 'description:', 'types:', 'objects:',
      'states:', '  - id: a', '    checkpoint: yes', '    label: 42', '    position: {x: "10", y: -2.5}', '    facts:',
      'problems:', '  - name: main', '    goals:', 'rules:', 'fallback:', '',
    ].join('\n'));
    expect(validate(value), errors(value)).toBe(true);
  });

  it('refuses a negated fact in an edge change and in the initial state', () => {
    const base = 'name: tiny\nrobot: clarc\n';
    expect(validate(parse(`${base}actions:\n  - {id: e, name: go, source: a, target: b, add: ["(not (p))"]}\n`))).toBe(false);
    expect(validate(parse(`${base}problems:\n  - {name: m, initial: ["(not (p))"], goals: []}\n`))).toBe(false);
    expect(validate(parse(`${base}problems:\n  - {name: m, initial: ["(noted x)", "(= (f) 3)"], goals: ["(not (p))"]}\n`))).toBe(true);
  });
});
