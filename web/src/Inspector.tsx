// Right column: add situations and actions, edit the selected box or arrow,
// and the problems (where the robot starts and what it must achieve).
import { useState } from 'react';
import { BoxFacts } from './BoxFacts';
import { FactInput, FactList } from './FactInput';
import { GoalNumbers, goalFacts } from './GoalNumbers';
import { MissingRules } from './MissingRules';
import type { Diagnostic } from './api';
import { EdgeInspector } from './EdgeInspector';
import { NumberForm, NumberList } from './NumberForm';
import { OptionsEditor } from './OptionsEditor';
import { isNumericValue, sameTerm } from './numbers';
import { addEdge, addState, removeState, slug, updateProblem, updateState, type CompiledEdges, type UseCase } from './model';
import type { Selection } from './Canvas';

interface Props {
  model: UseCase;
  compiled: CompiledEdges;
  diagnostics: readonly Diagnostic[];
  selection: Selection | null;
  problem: string;
  onChange: (model: UseCase) => void;
  onSelect: (selection: Selection | null) => void;
  onProblem: (name: string) => void;
}

export function Inspector({ model, compiled, diagnostics, selection, problem, onChange, onSelect, onProblem }: Props) {
  const [stateLabel, setStateLabel] = useState('');
  const [edgeSource, setEdgeSource] = useState('');
  const [edgeTarget, setEdgeTarget] = useState('');
  const [edgeName, setEdgeName] = useState('');
  const [problemName, setProblemName] = useState('');
  const states = model.states ?? [];
  const state = selection?.kind === 'state' ? states.find((s) => s.id === selection.id) : undefined;
  const edge = selection?.kind === 'edge' ? (model.actions ?? []).find((e) => e.id === selection.id) : undefined;
  const current = (model.problems ?? []).find((p) => p.name === problem) ?? (model.problems ?? [])[0];
  const initialFacts = (current?.initial ?? []).filter((x) => !isNumericValue(x));
  const initialValues = (current?.initial ?? []).filter(isNumericValue);
  const goals = current?.goals ?? [];
  const fallbackGoals = model.fallback?.goals ?? [];

  const addProblem = () => {
    const name = slug(problemName);
    if (!problemName.trim() || (model.problems ?? []).some((p) => p.name === name)) return;
    onChange({ ...model, problems: [...(model.problems ?? []), { name, initial: [...(current?.initial ?? [])], goals: [] }] });
    onProblem(name);
    setProblemName('');
  };
  const createState = () => {
    const label = stateLabel.trim();
    if (!label) return;
    const made = addState(model, label);
    onChange(made.model);
    onSelect({ kind: 'state', id: made.id });
    setStateLabel('');
  };
  const createEdge = () => {
    const source = edgeSource || states[0]?.id;
    const target = edgeTarget || states[0]?.id;
    if (!source || !target || !edgeName.trim()) return;
    const made = addEdge(model, source, target, edgeName);
    onChange(made.model);
    onSelect({ kind: 'edge', id: made.id });
    setEdgeName('');
  };

  return (
    <aside className="inspector" data-testid="inspector">
      <section>
        <h3>Add a situation</h3>
        <div className="row">
          <input data-testid="state-label" placeholder="e.g. At the charging base" value={stateLabel} onChange={(e) => setStateLabel(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && createState()} />
          <button data-testid="state-add" onClick={createState}>Add</button>
        </div>
      </section>
      {states.length > 0 && (
        <section>
          <h3>Add an action</h3>
          <div className="grid2">
            <label>from <select data-testid="edge-source" value={edgeSource || states[0].id} onChange={(e) => setEdgeSource(e.target.value)}>
              {states.map((s) => <option key={s.id} value={s.id}>{s.label || s.id}</option>)}
            </select></label>
            <label>to <select data-testid="edge-target" value={edgeTarget || states[0].id} onChange={(e) => setEdgeTarget(e.target.value)}>
              {states.map((s) => <option key={s.id} value={s.id}>{s.label || s.id}</option>)}
            </select></label>
          </div>
          <div className="row">
            <input data-testid="edge-name" placeholder="action, e.g. move" value={edgeName} onChange={(e) => setEdgeName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && createEdge()} />
            <button data-testid="edge-add" onClick={createEdge}>Add</button>
          </div>
        </section>
      )}

      <MissingRules model={model} compiled={compiled} onChange={onChange} />

      {state && (
        <section className="selected" data-testid="state-inspector">
          <h3>Situation <code>{state.id}</code></h3>
          <label>Name <input data-testid="state-edit-label" value={state.label ?? ''} onChange={(e) => onChange(updateState(model, state.id, { label: e.target.value }))} /></label>
          <label className="check"><input type="checkbox" data-testid="state-checkpoint" checked={!!state.checkpoint} onChange={(e) => onChange(updateState(model, state.id, { checkpoint: e.target.checked || undefined, checkpoint_recovery: e.target.checked ? state.checkpoint_recovery : undefined }))} /> Checkpoint (restart here after an interruption)</label>
          {state.checkpoint && (
            <label>After an interruption <select data-testid="state-checkpoint-recovery" value={state.checkpoint_recovery ?? 'keep'}
              onChange={(e) => onChange(updateState(model, state.id, { checkpoint_recovery: e.target.value === 'reachieve' ? 'reachieve' : undefined }))}>
              <option value="keep">keep what was reached here, go on from here</option>
              <option value="reachieve">do the step that reached here again</option>
            </select></label>
          )}
          <h4>Facts that hold here</h4>
          <BoxFacts model={model} facts={state.facts ?? []} testId="state-facts" label="Facts that hold here" onChange={(facts) => onChange(updateState(model, state.id, { facts }))} />
          <FactInput model={model} testId="fact-input" label="A fact that holds here" around={state.facts ?? []} present={state.facts ?? []} onAdd={(fact, m) => {
            const s = (m.states ?? []).find((x) => x.id === state.id)!;
            if (!(s.facts ?? []).includes(fact)) onChange(updateState(m, state.id, { facts: [...(s.facts ?? []), fact] }));
          }} />
          {current && (
            <div className="row" data-testid="state-problem-buttons">
              <button data-testid="state-start-here" title={`The robot starts in this situation (the start of ${current.name})`}
                onClick={() => onChange(updateProblem(model, current.name, { initial: [...(state.facts ?? []), ...(current.initial ?? []).filter(isNumericValue)] }))}>The robot starts here</button>
              <button data-testid="state-goal-here" title={`Reaching this situation is the goal of ${current.name}`}
                onClick={() => onChange(updateProblem(model, current.name, { goals: [...new Set([...(current.goals ?? []), ...(state.facts ?? [])])] }))}>Reach this in the end</button>
            </div>
          )}
          <h4>Numbers that must hold here</h4>
          <NumberList items={state.conditions ?? []} testId="state-conditions" onRemove={(i) => onChange(updateState(model, state.id, { conditions: (state.conditions ?? []).filter((_, j) => j !== i) }))} />
          <NumberForm model={model} kind="condition" testId="state-condition" onAdd={(text) => onChange(updateState(model, state.id, { conditions: [...(state.conditions ?? []), text] }))} />
          <button className="danger" data-testid="state-delete" onClick={() => { onChange(removeState(model, state.id)); onSelect(null); }}>Delete this situation</button>
        </section>
      )}

      {edge && <EdgeInspector model={model} edge={edge} compiled={compiled} diagnostics={diagnostics} onChange={onChange} onSelect={onSelect} />}

      <OptionsEditor model={model} selection={state || edge ? selection : null} onChange={onChange} />

      <section data-testid="problem-editor">
        <h3>Start and goal</h3>
        <div className="row">
          <select data-testid="problem-select" aria-label="Problem" value={current?.name ?? ''} onChange={(e) => onProblem(e.target.value)}>
            {(model.problems ?? []).map((p) => <option key={p.name} value={p.name}>{p.name}</option>)}
          </select>
          <input data-testid="problem-name" aria-label="Name of a new problem" placeholder="new problem" value={problemName} onChange={(e) => setProblemName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && addProblem()} />
          <button data-testid="problem-add" onClick={addProblem}>New</button>
        </div>
        {!current ? <p className="empty">No problem yet: add one to tell the robot where it starts and what to achieve.</p> : (
          <>
            <h4>At the start</h4>
            <FactList facts={initialFacts} testId="init-facts" label="At the start" onRemove={(i) => onChange(updateProblem(model, current.name, { initial: (current.initial ?? []).filter((x) => x !== initialFacts[i]) }))} />
            <FactInput model={model} testId="init-input" present={initialFacts} label="A fact at the start" onAdd={(fact, m) => onChange(updateProblem(m, current.name, { initial: [...(current.initial ?? []), fact] }))} />
            <h4>Numbers at the start</h4>
            <NumberList items={initialValues} testId="init-values" onRemove={(i) => onChange(updateProblem(model, current.name, { initial: (current.initial ?? []).filter((x) => x !== initialValues[i]) }))} />
            <NumberForm model={model} kind="value" testId="init-value" onAdd={(text) => onChange(updateProblem(model, current.name, { initial: [...(current.initial ?? []).filter((x) => !sameTerm(x, text)), text] }))} />
            <h4>Goal: what must be true at the end</h4>
            <FactList facts={goalFacts(goals)} testId="goal-facts" label="Goal" onRemove={(i) => onChange(updateProblem(model, current.name, { goals: goals.filter((x) => x !== goalFacts(goals)[i]) }))} />
            <FactInput model={model} testId="goal-input" present={current.goals ?? []} label="A goal fact" onAdd={(fact, m) => onChange(updateProblem(m, current.name, { goals: [...(current.goals ?? []), fact] }))} />
            <h4>Numbers at the end</h4>
            <GoalNumbers model={model} goals={goals} testId="goal-numbers" onChange={(next) => onChange(updateProblem(model, current.name, { goals: next }))} />
            <h4>Best plan: the one that makes</h4>
            {current.metric ? (
              <NumberList items={[current.metric]} testId="metric" onRemove={() => onChange(updateProblem(model, current.name, { metric: undefined }))} />
            ) : <NumberForm model={model} kind="metric" testId="metric-form" addLabel="Set" onAdd={(text) => onChange(updateProblem(model, current.name, { metric: text }))} />}
            <h4>If no plan reaches the goal, pursue instead (every problem)</h4>
            <FactList facts={goalFacts(fallbackGoals)} testId="fallback-facts" label="Fallback goals" onRemove={(i) => onChange({ ...model, fallback: { goals: fallbackGoals.filter((x) => x !== goalFacts(fallbackGoals)[i]) } })} />
            <FactInput model={model} testId="fallback-input" present={model.fallback?.goals ?? []} label="A fallback goal" onAdd={(fact, m) => onChange({ ...m, fallback: { goals: [...(m.fallback?.goals ?? []), fact] } })} />
            <GoalNumbers model={model} goals={fallbackGoals} testId="fallback-numbers" onChange={(next) => onChange({ ...model, fallback: { goals: next } })} />
            {(model.problems ?? []).length > 1 && (
              <button className="danger" data-testid="problem-delete" onClick={() => { onChange({ ...model, problems: (model.problems ?? []).filter((p) => p.name !== current.name) }); onProblem(''); }}>Delete this problem</button>
            )}
          </>
        )}
      </section>
    </aside>
  );
}
