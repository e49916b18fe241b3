// Left column: the robot and its catalogues, then the vocabulary of the use
// case (types, objects, predicates, functions) and its exogenous events.
import { useEffect, useRef, useState } from 'react';
import { api, CATALOGUE_NAMES, parseCsv, type CatalogueName, type RobotDocument, type RobotEntry } from './api';
import { CatalogueEditor } from './CatalogueEditor';
import { sidebarKey, type DiagnosticTarget, type SidebarKind } from './diagnosticTarget';
import { LowToHighEditor, EventLink } from './LowToHighEditor';
import { interruptionCandidates, readObject, readSignature, typeTree, type UseCase } from './model';
import { useRobotRevision } from './robotRevision';

// What a diagnostic asked the sidebar to show: an entry, or a catalogue row (diagnosticTarget.ts).
export type SidebarFocus = { target: Extract<DiagnosticTarget, { kind: 'sidebar' | 'catalogue' }>; serial: number };

interface Props { model: UseCase; robots: RobotEntry[]; onChange: (model: UseCase) => void; focus?: SidebarFocus | null }

function Section({ title, children, testId, open = true }: { title: string; children: React.ReactNode; testId: string; open?: boolean }) {
  return (
    <details className="section" open={open} data-testid={testId}>
      <summary>{title}</summary>
      {children}
    </details>
  );
}

const NAME = /^[a-z][a-z0-9_-]*$/;

export function Sidebar({ model, robots, onChange, focus }: Props) {
  const [robot, setRobot] = useState<RobotDocument | null>(null);
  const [openCatalogue, setOpenCatalogue] = useState<{ name: CatalogueName; highlight?: string } | null>(null);
  const [highlighted, setHighlighted] = useState('');
  const aside = useRef<HTMLElement | null>(null);
  const robotRevision = useRobotRevision(model.robot);
  const [typeName, setTypeName] = useState('');
  const [typeParent, setTypeParent] = useState('');
  const [objectName, setObjectName] = useState('');
  const [objectType, setObjectType] = useState('');
  const [predicateName, setPredicateName] = useState('');
  const [predicateParams, setPredicateParams] = useState('');
  const [functionName, setFunctionName] = useState('');
  const [functionParams, setFunctionParams] = useState('');
  const [eventPredicate, setEventPredicate] = useState('');
  const types = model.types ?? [];
  const typeNames = types.map((t) => t.name);

  useEffect(() => {
    if (!model.robot) { setRobot(null); return; }
    api.readRobot(model.robot).then(setRobot, () => setRobot(null));
  }, [model.robot, robotRevision]);

  // A diagnostic clicked in the Problems tab: open its section, scroll to its entry and mark it.
  useEffect(() => {
    if (!focus) return;
    const t = focus.target;
    if (t.kind === 'catalogue') { setOpenCatalogue({ name: t.catalogue, highlight: t.name }); return; }
    const key = sidebarKey(t.section, t.name);
    setHighlighted(key);
    const item = aside.current?.querySelector<HTMLElement>(`[data-sidebar-key="${CSS.escape(key)}"]`);
    const section = item?.closest('details');
    if (section) section.open = true;
    item?.scrollIntoView({ block: 'nearest' });
  }, [focus]);
  const mark = (section: SidebarKind, name: string) => {
    const key = sidebarKey(section, name);
    return { 'data-sidebar-key': key, className: highlighted === key ? 'highlighted' : undefined };
  };

  const addType = () => {
    const name = typeName.trim().toLowerCase();
    if (!NAME.test(name) || typeNames.includes(name)) return;
    onChange({ ...model, types: [...types, typeParent ? { name, parent: typeParent } : { name }] });
    setTypeName('');
  };
  // "charging_base", "hall call", "patient01 patient", "charging_base: point" (declaring the type point).
  const objectRead = readObject(objectName, typeNames, objectType || typeNames[0]);
  const addObject = () => {
    if (!objectRead || (model.objects ?? []).some((o) => o.name === objectRead.name)) return;
    const { name, type, newType } = objectRead;
    onChange({ ...model, types: newType ? [...types, { name: type }] : types, objects: [...(model.objects ?? []), { name, type }] });
    setObjectName('');
  };
  const parseParams = (text: string) => text.split(/[\s,]+/).map((p) => p.trim().toLowerCase()).filter((p) => p.length > 0);
  // With its argument types in their own field, the name is taken as typed; else the name field
  // holds the whole declaration: "robot_at(point)" or "robot at point" (readSignature).
  const readDeclaration = (name: string, params: string) => (params.trim()
    ? { signature: { name: name.trim().toLowerCase(), parameters: parseParams(params) }, types: [] }
    : readSignature(name, typeNames));
  const addSignature = (kind: 'predicates' | 'functions', name: string, params: string) => {
    const read = readDeclaration(name, params);
    if (!read || !NAME.test(read.signature.name) || (model[kind] ?? []).some((p) => p.name === read.signature.name)) return false;
    onChange({ ...model, types: read.types.length ? [...types, ...read.types.map((t) => ({ name: t }))] : types, [kind]: [...(model[kind] ?? []), read.signature] });
    return true;
  };
  // What the entry declares, shown before Enter when it reads as more than a name.
  const declares = (name: string, params: string) => {
    const read = params.trim() ? null : readDeclaration(name, params);
    if (!read || (read.signature.parameters.length === 0 && !/[\s(]/.test(name.trim()))) return null;
    return `declares ${read.signature.name}(${read.signature.parameters.join(', ')})${read.types.length ? ` and the type${read.types.length > 1 ? 's' : ''} ${read.types.join(', ')}` : ''}`;
  };
  const addEvent = (predicate: string) => onChange({ ...model, events: [...(model.events ?? []), { predicate, recovery: 'handlers' }] });
  const suggestedEvents = interruptionCandidates(model);
  const predicateDeclares = declares(predicateName, predicateParams);
  const functionDeclares = declares(functionName, functionParams);

  const addPredicate = () => { if (addSignature('predicates', predicateName, predicateParams)) { setPredicateName(''); setPredicateParams(''); } };
  const addFunction = () => { if (addSignature('functions', functionName, functionParams)) { setFunctionName(''); setFunctionParams(''); } };

  return (
    <aside className="sidebar" data-testid="sidebar" ref={aside}>
      <Section title="Robot" testId="section-robot">
        {robots.length === 0 ? (
          <p className="empty">This project has no robot profiles yet. Put one in the project's <code>robots/</code> folder (a folder of CSV catalogues).</p>
        ) : (
          <select data-testid="robot-select" value={model.robot ?? ''} onChange={(e) => onChange({ ...model, robot: e.target.value })}>
            <option value="">Choose the robot…</option>
            {robots.map((r) => <option key={r.name} value={r.name}>{r.name}</option>)}
          </select>
        )}
        {robot && (
          <ul className="catalogues" data-testid="robot-catalogues">
            {CATALOGUE_NAMES.map((name) => {
              const file = robot.files.find((f) => f.name === `${name}.csv`);
              const rows = file ? Math.max(0, parseCsv(file.text).length - 1) : null;
              return (
                <li key={name}>
                  <button className="link" data-testid={`catalogue-${name}.csv`} title={`Edit ${name}.csv`} onClick={() => setOpenCatalogue({ name })}>
                    ✎ {name} ({rows === null ? 'none yet' : rows})
                  </button>
                </li>
              );
            })}
          </ul>
        )}
        {openCatalogue && model.robot && (
          <CatalogueEditor robot={model.robot} catalogue={openCatalogue.name} highlight={openCatalogue.highlight} onClose={() => setOpenCatalogue(null)} />
        )}
      </Section>

      <Section title={`Types (${types.length})`} testId="section-types">
        <p className="help">Kinds of things the robot deals with: places, people…</p>
        <ul className="tree" data-testid="type-list">
          {typeTree(model).map((t) => (
            <li key={t.name} style={{ paddingLeft: 8 + t.depth * 14 }} {...mark('type', t.name)}>
              {t.depth > 0 ? '└ ' : ''}{t.name}
              <button className="icon" title="Remove" onClick={() => onChange({ ...model, types: types.filter((x) => x.name !== t.name) })}>×</button>
            </li>
          ))}
        </ul>
        <div className="row">
          <input data-testid="type-name" placeholder="new type, e.g. point" value={typeName} onChange={(e) => setTypeName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && addType()} />
          <select data-testid="type-parent" value={typeParent} onChange={(e) => setTypeParent(e.target.value)} title="A kind of…">
            <option value="">(top level)</option>
            {typeNames.map((t) => <option key={t} value={t}>a kind of {t}</option>)}
          </select>
          <button data-testid="type-add" onClick={addType}>Add</button>
        </div>
      </Section>

      <Section title={`Objects (${(model.objects ?? []).length})`} testId="section-objects">
        <p className="help">The actual places, people and things, each of a type.</p>
        <ul data-testid="object-list">
          {(model.objects ?? []).map((o) => (
            <li key={o.name} {...mark('object', o.name)}>
              <code>{o.name}</code> <small>{o.type}</small>
              <button className="icon" title="Remove" onClick={() => onChange({ ...model, objects: (model.objects ?? []).filter((x) => x.name !== o.name) })}>×</button>
            </li>
          ))}
        </ul>
        {typeNames.length === 0 && <p className="empty">Add a type first, or give it after a colon: <code>charging_base: point</code>.</p>}
        <div className="row">
          <input data-testid="object-name" aria-label="New object" placeholder={typeNames.length ? 'e.g. charging_base' : 'e.g. charging_base: point'} value={objectName}
            onChange={(e) => setObjectName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && addObject()} />
          {typeNames.length > 0 && (
            <select data-testid="object-type" aria-label="Its type" value={objectType || typeNames[0]} onChange={(e) => setObjectType(e.target.value)}>
              {typeNames.map((t) => <option key={t} value={t}>{t}</option>)}
            </select>
          )}
          <button data-testid="object-add" onClick={addObject}>Add</button>
        </div>
        {objectRead && objectName.trim() && (objectRead.newType || objectRead.type !== (objectType || typeNames[0]) || objectRead.name !== objectName.trim().toLowerCase()) && (
          <small className="help" data-testid="object-preview">declares {objectRead.name}, a {objectRead.type}{objectRead.newType ? ' (a new type)' : ''}</small>
        )}
      </Section>

      <Section title={`Predicates (${(model.predicates ?? []).length})`} testId="section-predicates">
        <p className="help">Facts that can be true or false, e.g. <code>robot_at(point)</code>. You can also declare them while typing a fact.</p>
        <ul data-testid="predicate-list">
          {(model.predicates ?? []).map((p) => (
            <li key={p.name} {...mark('predicate', p.name)}>
              <code>{p.name}({p.parameters.join(', ')})</code>
              <button className="icon" title="Remove" onClick={() => onChange({ ...model, predicates: (model.predicates ?? []).filter((x) => x.name !== p.name) })}>×</button>
            </li>
          ))}
        </ul>
        <div className="row">
          <input data-testid="predicate-name" aria-label="New predicate name" placeholder="name, or robot_at(point)" value={predicateName} onChange={(e) => setPredicateName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && addPredicate()} />
          <input data-testid="predicate-params" aria-label="Its argument types" placeholder="argument types" value={predicateParams} onChange={(e) => setPredicateParams(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && addPredicate()} />
          <button data-testid="predicate-add" onClick={addPredicate}>Add</button>
        </div>
        {predicateDeclares && <small className="help" data-testid="predicate-preview">{predicateDeclares}</small>}
      </Section>

      <Section title={`Functions (${(model.functions ?? []).length})`} testId="section-functions" open={false}>
        <p className="help">Numbers the robot tracks, e.g. <code>battery_level()</code>.</p>
        <ul>
          {(model.functions ?? []).map((p) => (
            <li key={p.name} {...mark('function', p.name)}>
              <code>{p.name}({p.parameters.join(', ')})</code>
              <button className="icon" title="Remove" onClick={() => onChange({ ...model, functions: (model.functions ?? []).filter((x) => x.name !== p.name) })}>×</button>
            </li>
          ))}
        </ul>
        <div className="row">
          <input data-testid="function-name" aria-label="New function name" placeholder="name" value={functionName} onChange={(e) => setFunctionName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && addFunction()} />
          <input data-testid="function-params" aria-label="Its argument types" placeholder="argument types" value={functionParams} onChange={(e) => setFunctionParams(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && addFunction()} />
          <button data-testid="function-add" onClick={addFunction}>Add</button>
        </div>
        {functionDeclares && <small className="help" data-testid="function-preview">{functionDeclares}</small>}
      </Section>

      <Section title={`Interruptions (${(model.events ?? []).length})`} testId="section-events" open={(model.events ?? []).length > 0}>
        <p className="help">Things that can happen from outside and break the normal flow, like a cancelled call.</p>
        <ul data-testid="event-list">
          {(model.events ?? []).map((ev, i) => (
            <li key={ev.predicate} {...mark('event', ev.predicate)}>
              <code>{ev.predicate}</code>
              <select
                value={ev.recovery ?? 'handlers'}
                title="How the robot recovers"
                onChange={(e) => onChange({ ...model, events: (model.events ?? []).map((x, j) => (j === i ? { ...x, recovery: e.target.value as 'handlers' | 'checkpoint' } : x)) })}
              >
                <option value="handlers">handled by actions</option>
                <option value="checkpoint">restart from last checkpoint</option>
              </select>
              <button className="icon" title="Remove" onClick={() => onChange({ ...model, events: (model.events ?? []).filter((_, j) => j !== i) })}>×</button>
              <EventLink model={model} predicate={ev.predicate} onChange={onChange} />
            </li>
          ))}
        </ul>
        {suggestedEvents.length > 0 && (
          <div className="row fact-reuse" role="group" aria-label="Suggested interruptions">
            <small>nothing drawn makes these true:</small>
            {suggestedEvents.map((p) => <button key={p} className="chip" data-testid={`event-suggest-${p}`} title={`Make ${p} an interruption`} onClick={() => addEvent(p)}>{p}</button>)}
          </div>
        )}
        <div className="row">
          <select data-testid="event-predicate" value={eventPredicate} onChange={(e) => setEventPredicate(e.target.value)}>
            <option value="">Choose a predicate…</option>
            {(model.predicates ?? []).filter((p) => !(model.events ?? []).some((e) => e.predicate === p.name)).map((p) => <option key={p.name} value={p.name}>{p.name}</option>)}
          </select>
          <button data-testid="event-add" disabled={!eventPredicate} onClick={() => { addEvent(eventPredicate); setEventPredicate(''); }}>Add</button>
        </div>
      </Section>
      <Section title="When the robot reports (low-to-high rules)" testId="section-low-to-high" open={!!model.rules?.low_to_high}>
        <p className="help">What a change of one of the robot's variables does to the plan's facts and numbers.</p>
        <div {...mark('low-to-high', '')}><LowToHighEditor model={model} onChange={onChange} /></div>
      </Section>
    </aside>
  );
}
