// Automatic layout with dagre, in a module of its own: the studio loads it
// (and dagre) only when someone presses Arrange (see App.tsx).
import dagre from '@dagrejs/dagre';
import { stateBoxSize } from './geometry';
import { labelSize, type CompiledEdges, type UseCase } from './model';

// Automatic layout (dagre, left to right); returns the model with new positions.
export function autoLayout(model: UseCase, compiled?: CompiledEdges): UseCase {
  // Edge labels get their own room: dagre places each label like a small node
  // in a rank of its own between the two boxes, with the label's real size
  // (geometry.ts), so the column between two ranks is wide enough for the
  // labels and the boxes are spread far enough apart vertically for them.
  const graph = new dagre.graphlib.Graph({ multigraph: true });
  graph.setGraph({ rankdir: 'LR', nodesep: 50, ranksep: 60, edgesep: 24, marginx: 20, marginy: 20 });
  graph.setDefaultEdgeLabel(() => ({}));
  for (const s of model.states ?? []) graph.setNode(s.id, stateBoxSize(s.facts ?? []));
  for (const e of model.actions ?? []) {
    if (!graph.hasNode(e.source) || !graph.hasNode(e.target)) continue;
    const size = labelSize(e, compiled);
    graph.setEdge(e.source, e.target, { width: size.width + 12, height: size.height + 12, labelpos: 'c' }, e.id);
  }
  dagre.layout(graph);
  return {
    ...model,
    states: (model.states ?? []).map((s) => {
      const node = graph.node(s.id);
      return node ? { ...s, position: { x: Math.round(node.x - node.width / 2), y: Math.round(node.y - node.height / 2) } } : s;
    }),
  };
}

