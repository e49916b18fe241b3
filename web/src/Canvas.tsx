// The drawing: partial states as boxes listing their facts, actions as edges
// labelled with their name and changes. Drag from a box's right handle to
// another box to add an action; drag boxes to move them.
import { memo, useCallback, useEffect, useMemo, useState } from 'react';
import {
  Background, BaseEdge, Controls, EdgeLabelRenderer, getBezierPath, Handle, MiniMap, Position, ReactFlow,
  applyNodeChanges, type Connection, type EdgeProps, type Node, type NodeChange, type NodeProps, type Edge as FlowEdge,
  type ReactFlowInstance, ReactFlowProvider,
} from '@xyflow/react';
import '@xyflow/react/dist/style.css';
import { stateBoxSize, placeLabels, type Rect } from './geometry';
import { edgeArguments, edgeChanges, edgeNeedsRule, labelRequests, optionColours, type CompiledEdges, type UseCase } from './model';

export interface Selection { kind: 'state' | 'edge'; id: string }

interface StateData extends Record<string, unknown> {
  label: string;
  facts: string[];
  checkpoint: boolean;
  colour?: string;
  error: boolean;
  planned: boolean;
  focused: boolean;
  current: boolean;  // a run's belief matches this box
  onRename: (label: string) => void;
}

function StateBox({ id, data, selected }: NodeProps<Node<StateData>>) {
  const [editing, setEditing] = useState(false);
  const [label, setLabel] = useState(data.label);
  const classes = ['state-box', selected ? 'selected' : '', data.error ? 'has-error' : '', data.planned ? 'in-plan' : '',
    data.focused ? 'focused' : '', data.current ? 'run-current' : ''].join(' ');
  return (
    <div className={classes} data-testid={`state-box-${id}`} data-current={data.current ? 'true' : undefined}
      style={{ ...stateBoxSize(data.facts), ...(data.colour ? { borderTopColor: data.colour } : {}) }}>
      <Handle type="target" position={Position.Left} />
      <div className="state-title" onDoubleClick={() => { setLabel(data.label); setEditing(true); }}>
        {editing ? (
          <input
            className="nodrag"
            autoFocus
            data-testid={`state-label-edit-${id}`}
            value={label}
            onChange={(e) => setLabel(e.target.value)}
            onBlur={() => { setEditing(false); data.onRename(label); }}
            onKeyDown={(e) => { if (e.key === 'Enter') { setEditing(false); data.onRename(label); } if (e.key === 'Escape') setEditing(false); }}
          />
        ) : (
          <span>{data.label}</span>
        )}
        {data.checkpoint && <span className="badge" title="Checkpoint: the plan restarts here after an interruption">⚑ checkpoint</span>}
      </div>
      {data.facts.length === 0 ? <div className="state-empty">no facts yet</div> : (
        <ul>{data.facts.map((f, i) => <li key={i} title={f}>{f}</li>)}</ul>
      )}
      <Handle type="source" position={Position.Right} />
    </div>
  );
}

interface EdgeData extends Record<string, unknown> {
  name: string;
  args: string;  // the compiled parameters' objects, "(charging_base, hall_announce)"
  // The compiled changes (model.ts edgeChanges): what the server says this arrow does.
  add: string[];
  del: string[];
  numeric: string[];
  pending: boolean;
  needsRule: boolean;
  onPick: () => void;  // a click on the label selects the arrow, as one on its line does
  colour?: string;
  error: boolean;
  steps: number[];
  focused: boolean;
  current: boolean;  // a run's running action
  // Where the label goes (flow coordinates, top-left), from placeLabels.
  label?: Rect;
}

function ActionEdge(props: EdgeProps<FlowEdge<EdgeData>>) {
  const { id, sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition, data, selected, markerEnd } = props;
  const label = data?.label;
  // The edge runs through its label: into its left side, out of its right side.
  let path: string;
  let box: { x: number; y: number; width?: number; height?: number };
  if (label) {
    const midY = label.y + label.height / 2;
    const [into] = getBezierPath({ sourceX, sourceY, sourcePosition, targetX: label.x, targetY: midY, targetPosition: Position.Left });
    const [out] = getBezierPath({ sourceX: label.x + label.width, sourceY: midY, sourcePosition: Position.Right, targetX, targetY, targetPosition });
    path = `${into} ${out}`;
    box = label;
  } else {
    const [whole, labelX, labelY] = getBezierPath({ sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition });
    path = whole;
    box = { x: labelX, y: labelY };
  }
  const planned = (data?.steps.length ?? 0) > 0;
  const current = !!data?.current;
  const stroke = data?.error ? '#d62728' : current ? '#1a7f37' : planned ? '#f5a400' : selected || data?.focused ? '#0b5cad' : data?.colour ?? '#777';
  return (
    <>
      <BaseEdge id={id} path={path} markerEnd={markerEnd} style={{ stroke, strokeWidth: current ? 4.5 : planned || selected ? 3 : 1.6 }} />
      <EdgeLabelRenderer>
        <div
          className={`edge-label ${planned ? 'in-plan' : ''} ${current ? 'run-current' : ''} ${data?.error ? 'has-error' : ''} ${selected || data?.focused ? 'selected' : ''}`}
          data-testid={`edge-label-${id}`} data-current={current ? 'true' : undefined}
          onClick={(event) => { event.stopPropagation(); data?.onPick(); }}
          style={label
            ? { width: label.width, height: label.height, transform: `translate(${box.x}px, ${box.y}px)` }
            : { transform: `translate(-50%, -50%) translate(${box.x}px, ${box.y}px)` }}
        >
          <div className="edge-name">
            {planned && <span className="step-numbers" data-testid={`edge-steps-${id}`}>{data!.steps.join(', ')}</span>}
            <b data-testid={`edge-heading-${id}`}>{data?.name}</b>
            {data?.needsRule && <span className="no-rule" data-testid={`edge-no-rule-${id}`} title="No translation rule decomposes this action: the robot would be sent nothing. Write its rule under Translation rules."> ⚠</span>}
          </div>
          {data?.args && <div className="args" title={data.args} data-testid={`edge-args-${id}`}>{data.args}</div>}
          {data?.add.map((f) => <div key={`a${f}`} className="add" title={f} data-testid={`edge-change-${id}`}>+ {f}</div>)}
          {data?.del.map((f) => <div key={`d${f}`} className="del" title={f} data-testid={`edge-change-${id}`}>− {f}</div>)}
          {data?.numeric.map((f) => <div key={`n${f}`} className="num" title={f} data-testid={`edge-change-${id}`}>{f}</div>)}
          {data?.pending && <div className="pending" title="being checked">…</div>}
        </div>
      </EdgeLabelRenderer>
    </>
  );
}

// Whether a box shows the same (its rename callback aside).
function sameBox(a: StateData, b: StateData): boolean {
  return a.label === b.label && a.checkpoint === b.checkpoint && a.colour === b.colour && a.error === b.error && a.planned === b.planned
    && a.focused === b.focused && a.current === b.current && a.facts.length === b.facts.length && a.facts.every((f, i) => f === b.facts[i]);
}

const same = (fact: string) => fact;
const nodeTypes = { state: StateBox };
const edgeTypes = { action: ActionEdge };

interface Props {
  model: UseCase;
  selection: Selection | null;
  errorElements: Set<string>;
  planSteps: Map<string, number[]>;
  // The server's compiled arrows (check/refresh answer): what each label shows.
  compiled: CompiledEdges;
  // How a fact is shown: PDDL as it is, or in plain words (model.ts factWords).
  factText?: (fact: string) => string;
  plannedStates: Set<string>;
  // While a run is shown: its running action's arrow and the box its belief matches.
  currentEdge?: string | null;
  currentState?: string | null;
  onSelect: (selection: Selection | null) => void;
  onMove: (moves: { id: string; x: number; y: number }[]) => void;
  onConnect: (source: string, target: string) => void;
  onRenameState: (id: string, label: string) => void;
  // Set when a diagnostic is clicked: the canvas brings that box into view.
  focus: { id: string; serial: number } | null;
  layoutSerial: number;
}

// The studio loads this module (React Flow and all) lazily: App.tsx imports it with React.lazy.
// Memoised: a run's event that changes nothing drawn does not re-render 500 boxes.
function Canvas(props: Props) {
  return <ReactFlowProvider><FlowCanvas {...props} /></ReactFlowProvider>;
}
export default memo(Canvas);

function FlowCanvas({ model, selection, errorElements, planSteps, compiled, factText = same, plannedStates, currentEdge = null, currentState = null, onSelect, onMove, onConnect, onRenameState, focus, layoutSerial }: Props) {
  const colours = useMemo(() => optionColours(model), [model]);
  const [flow, setFlow] = useState<ReactFlowInstance<Node<StateData>, FlowEdge<EdgeData>> | null>(null);
  const derivedNodes = useMemo<Node<StateData>[]>(
    () => (model.states ?? []).map((s, i) => ({
      id: s.id,
      type: 'state',
      position: s.position ?? { x: (i % 4) * 260, y: Math.floor(i / 4) * 200 },
      selected: selection?.kind === 'state' && selection.id === s.id,
      data: {
        label: s.label || s.id, facts: (s.facts ?? []).map(factText), checkpoint: !!s.checkpoint, colour: colours.get(s.id),
        error: errorElements.has(s.id), planned: plannedStates.has(s.id),
        focused: selection?.kind === 'state' && selection.id === s.id, current: currentState === s.id,
        onRename: (label: string) => onRenameState(s.id, label),
      },
    })),
    [model, colours, errorElements, plannedStates, selection, onRenameState, currentState, factText],
  );
  const [nodes, setNodes] = useState(derivedNodes);
  // A box whose content did not change keeps its node object (and React Flow its
  // measured size): a run's event that moves the highlight re-renders two boxes, not all.
  useEffect(() => setNodes((current) => {
    const byId = new Map(current.map((n) => [n.id, n]));
    return derivedNodes.map((d) => {
      const c = byId.get(d.id);
      if (!c) return d;
      if (c.selected === d.selected && c.position.x === d.position.x && c.position.y === d.position.y && sameBox(c.data, d.data)) return c;
      return { ...c, position: d.position, selected: d.selected, data: d.data };
    });
  }), [derivedNodes]);

  // Labels follow the boxes as they are dragged: placed from the current node positions.
  const positions = nodes.map((n) => `${n.id}:${n.position.x},${n.position.y}`).join(' ');
  const labels = useMemo(() => {
    const facts = new Map((model.states ?? []).map((s) => [s.id, s.facts ?? []]));
    const boxes = new Map<string, Rect>(nodes.map((n) => [n.id, { ...n.position, ...stateBoxSize(facts.get(n.id) ?? []) }]));
    return placeLabels(boxes, labelRequests(model, planSteps, compiled));
    // Positions, not the node objects: a highlight changes no label's place.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [model, positions, planSteps, compiled]);

  const edges = useMemo<FlowEdge<EdgeData>[]>(
    () => (model.actions ?? []).map((e) => {
      const changes = edgeChanges(e, compiled);
      return {
        id: e.id, source: e.source, target: e.target, type: 'action',
        selected: selection?.kind === 'edge' && selection.id === e.id,
        markerEnd: { type: 'arrowclosed' as never },
        data: { name: e.name, args: edgeArguments(e, compiled), add: changes.add.map(factText), del: changes.del.map(factText), numeric: changes.numeric, pending: changes.pending,
          needsRule: edgeNeedsRule(e, compiled), onPick: () => onSelect({ kind: 'edge', id: e.id }), colour: colours.get(e.id), error: errorElements.has(e.id),
          steps: planSteps.get(e.id) ?? [], focused: selection?.kind === 'edge' && selection.id === e.id, label: labels.get(e.id),
          current: currentEdge === e.id },
      };
    }),
    [model, colours, errorElements, planSteps, selection, labels, compiled, onSelect, factText, currentEdge],
  );

  // Bring the element a diagnostic points at into view.
  useEffect(() => {
    if (!flow || !focus) return;
    const node = flow.getNode(focus.id);
    if (node) flow.fitView({ nodes: [node], maxZoom: 1.2, duration: 200, padding: 1.5 });
  }, [flow, focus]);

  // Refit when boxes are added or removed, or the layout is rearranged, so all stay in view.
  const stateCount = (model.states ?? []).length;
  useEffect(() => {
    if (flow) window.requestAnimationFrame(() => flow.fitView({ maxZoom: 1, padding: 0.15 }));
  }, [flow, stateCount, layoutSerial]);

  // Stable handlers: React Flow hands them to every box, so new ones would re-render all of them.
  const handlers = useMemo(() => ({
    onNodeDragStop: (_: unknown, __: unknown, dragged: Node<StateData>[]) =>
      onMove(dragged.map((n) => ({ id: n.id, x: Math.round(n.position.x), y: Math.round(n.position.y) }))),
    onNodeClick: (_: unknown, node: Node<StateData>) => onSelect({ kind: 'state', id: node.id }),
    onEdgeClick: (_: unknown, edge: FlowEdge<EdgeData>) => onSelect({ kind: 'edge', id: edge.id }),
    onPaneClick: () => onSelect(null),
    onConnect: (c: Connection) => { if (c.source && c.target) onConnect(c.source, c.target); },
  }), [onMove, onSelect, onConnect]);

  const onNodesChange = useCallback((changes: NodeChange<Node<StateData>>[]) => {
    setNodes((current) => applyNodeChanges(changes, current));
  }, []);

  if ((model.states ?? []).length === 0) {
    return (
      <div className="canvas empty-state" data-testid="canvas-empty">
        <h2>Draw what the robot does</h2>
        <p>Each <b>box</b> is a situation the robot can be in, described by a few facts, like <code>(robot_at charging_base)</code>.</p>
        <p>Each <b>arrow</b> is an action that takes the robot from one situation to the next.</p>
        <p>Start with <b>Add a situation</b> on the right. Then drag from the dot on the right of a box to another box to add an action.</p>
      </div>
    );
  }

  return (
    <div className="canvas" data-testid="canvas">
      <ReactFlow<Node<StateData>, FlowEdge<EdgeData>>
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        edgeTypes={edgeTypes}
        onInit={setFlow}
        onNodesChange={onNodesChange}
        onNodeDragStop={handlers.onNodeDragStop}
        onNodeClick={handlers.onNodeClick}
        onEdgeClick={handlers.onEdgeClick}
        onPaneClick={handlers.onPaneClick}
        onConnect={handlers.onConnect}
        deleteKeyCode={null}
        fitView
        fitViewOptions={{ maxZoom: 1, padding: 0.15 }}
        minZoom={0.2}
      >
        <Background />
        <MiniMap pannable zoomable />
        <Controls />
      </ReactFlow>
      {(model.options ?? []).length > 0 && (
        <div className="legend" data-testid="options-legend">
          {(model.options ?? []).map((o) => (
            <div key={o.name}><span className="swatch" style={{ background: colours.get(o.states?.[0] ?? '') ?? o.colour }} /> {o.name}</div>
          ))}
        </div>
      )}
    </div>
  );
}
