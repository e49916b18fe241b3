// Hooks of the rule editors: the robot's catalogues, and a rule block read by
// the server's rules library whenever its text changes.
import { useEffect, useState } from 'react';
import { api, ApiError, parseCsv } from './api';
import type { UseCase } from './model';
import { useRobotRevision } from './robotRevision';
import { catalogues, insertAfter, splice, type Catalogues, type HighRule, type LowRule, type ReadRules } from './rules';

const EMPTY: Catalogues = { lowActions: [], speechTypes: [], speechIds: [], animations: [], variables: [] };

export function useCatalogues(robot: string | undefined): Catalogues {
  const [value, setValue] = useState<Catalogues>(EMPTY);
  const revision = useRobotRevision(robot);  // read again after a catalogue is saved
  useEffect(() => {
    if (!robot) { setValue(EMPTY); return; }
    let live = true;
    api.readRobot(robot).then(
      (doc) => { if (live) setValue(catalogues(doc.files.map((f) => ({ name: f.name, rows: parseCsv(f.text) })))); },
      () => { if (live) setValue(EMPTY); });
    return () => { live = false; };
  }, [robot, revision]);
  return value;
}

// The parsed block, with the text it was parsed from (null until the first answer).
export function useReadRules(text: string): { text: string; read: ReadRules } | null {
  const [value, setValue] = useState<{ text: string; read: ReadRules } | null>(null);
  useEffect(() => {
    let live = true;
    api.readRules(text).then((read) => { if (live) setValue({ text, read }); }, () => { /* offline: the banner says so */ });
    return () => { live = false; };
  }, [text]);
  return value;
}

// One rule block of the use case (`high_to_low` or `low_to_high`) as the
// editors use it: the last reading, whether it is stale, and `save`, which
// writes one rule through the server and puts its text where the rule was
// (appended when new, removed when `rule` is null).
export function useRuleBlock(model: UseCase, key: 'high_to_low' | 'low_to_high', onChange: (model: UseCase) => void) {
  const block = model.rules?.[key] ?? '';
  const parsed = useReadRules(block);
  const [saving, setSaving] = useState(false);
  const [error, setError] = useState('');
  const setBlock = (text: string) => onChange({ ...model, rules: { ...model.rules, [key]: text } });
  // `after`: a new rule goes on the lines after this one rather than at the end of the block.
  const save = async (rule: HighRule | LowRule | null, at: { start?: number; end?: number } | null, after: { end?: number } | null = null) => {
    setSaving(true);
    try {
      let text = '';
      if (rule) text = (await api.writeRules({ [key]: [rule] }))[key][0];
      setError('');
      setBlock(after && !at ? insertAfter(block, after, text) : splice(block, at, text));
    } catch (e) {
      setError(e instanceof ApiError ? e.message : 'the rule could not be written');
    } finally {
      setSaving(false);
    }
  };
  return {
    block,
    setBlock,
    // Until the server has read the current text, the last reading is shown but
    // cannot be edited: every edit starts from the rules as they now read.
    stale: !parsed || parsed.text !== block || saving,
    current: parsed && parsed.text === block ? parsed.read : null,
    shown: parsed?.read ?? null,
    error,
    save,
  };
}
