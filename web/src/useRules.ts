// Hooks of the rule editors: the robot's catalogues, and a rule block read by
// the server's rules library whenever its text changes.
import { useEffect, useState } from 'react';
import { api, parseCsv } from './api';
import { catalogues, type Catalogues, type ReadRules } from './rules';

const EMPTY: Catalogues = { lowActions: [], speechTypes: [], speechIds: [], animations: [], variables: [] };

export function useCatalogues(robot: string | undefined): Catalogues {
  const [value, setValue] = useState<Catalogues>(EMPTY);
  useEffect(() => {
    if (!robot) { setValue(EMPTY); return; }
    let live = true;
    api.readRobot(robot).then(
      (doc) => { if (live) setValue(catalogues(doc.files.map((f) => ({ name: f.name, rows: parseCsv(f.text) })))); },
      () => { if (live) setValue(EMPTY); });
    return () => { live = false; };
  }, [robot]);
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
