// Automatic layout with dagre, in a module of its own: the studio loads it
// (and dagre) only when someone presses Arrange (see App.tsx).
import dagre from '@dagrejs/dagre';
import { stateBoxSize, type Rect } from './geometry';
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
  const placed = new Map<string, Rect>();
  for (const s of model.states ?? []) {
    const node = graph.node(s.id);
    if (node) placed.set(s.id, { x: node.x - node.width / 2, y: node.y - node.height / 2, width: node.width, height: node.height });
  }
  const wrapped = wrapColumns(placed);
  return {
    ...model,
    states: (model.states ?? []).map((s) => {
      const r = wrapped.get(s.id);
      return r ? { ...s, position: { x: Math.round(r.x), y: Math.round(r.y) } } : s;
    }),
  };
}

// Widest row before the layout wraps: about one screen of boxes and labels.
export const ROW_WIDTH = 1500;
const ROW_GAP = 110;  // between two rows: room for the labels of the arrows that wrap

// A long chain laid out left to right makes one row far wider than the screen.
// Its columns (the boxes dagre puts at one x, its ranks) are then cut into rows
// like lines of text: each row holds the next columns that fit in ROW_WIDTH,
// below the one before, so a chain of 11 boxes reads in two or three lines.
export function wrapColumns(boxes: ReadonlyMap<string, Rect>): Map<string, Rect> {
  const columns: { left: number; right: number; ids: string[] }[] = [];
  const sorted = [...boxes].sort(([, a], [, b]) => a.x - b.x);
  for (const [id, r] of sorted) {
    const last = columns[columns.length - 1];
    // Boxes whose x ranges overlap stand in one column.
    if (last && r.x < last.right) { last.ids.push(id); last.right = Math.max(last.right, r.x + r.width); }
    else columns.push({ left: r.x, right: r.x + r.width, ids: [id] });
  }
  const first = columns[0];
  const end = columns[columns.length - 1];
  if (!first || end.right - first.left <= ROW_WIDTH) return new Map(boxes);
  const rows: (typeof columns)[] = [];
  for (const column of columns) {
    const row = rows[rows.length - 1];
    if (row && column.right - row[0].left <= ROW_WIDTH) row.push(column);
    else rows.push([column]);
  }
  const out = new Map<string, Rect>();
  let top = Math.min(...[...boxes.values()].map((r) => r.y));
  for (const row of rows) {
    const ids = row.flatMap((c) => c.ids);
    const rects = ids.map((id) => boxes.get(id)!);
    const minY = Math.min(...rects.map((r) => r.y));
    const maxY = Math.max(...rects.map((r) => r.y + r.height));
    const dx = first.left - row[0].left;
    const dy = top - minY;
    for (const id of ids) {
      const r = boxes.get(id)!;
      out.set(id, { ...r, x: r.x + dx, y: r.y + dy });
    }
    top += maxY - minY + ROW_GAP;
  }
  return out;
}

