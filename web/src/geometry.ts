// Sizes and places of what the canvas draws: state boxes and edge labels.
// The canvas gives boxes and labels exactly these sizes (inline width/height,
// overflow hidden), so the layout (dagre, model.ts) and the label placement
// below work on the rectangles the browser really draws. Pure: tested by
// Vitest (geometry.test.ts) and checked in Chromium by e2e/run.mjs.

export interface Rect { x: number; y: number; width: number; height: number } // x, y: top-left corner
export interface Size { width: number; height: number }

export const BOX_WIDTH = 220;
const BOX_HEAD = 46;     // borders, title row, list padding
const FACT_LINE = 15;    // one fact in the box (CSS line-height)
const LABEL_LINE = 14;   // one line of an edge label (CSS line-height)
const LABEL_PAD = 8;     // label padding and border, both sides together
const NAME_CHAR = 6.6;   // bold 10.5px sans: a generous average character width
const FACT_CHAR = 6.5;   // 10.5px monospace (DejaVu Sans Mono: 0.602 em = 6.3px)
const LABEL_MIN = 70;
const LABEL_MAX = 240;
const GAP = 6;           // free space kept around each label

export function stateBoxSize(facts: readonly string[]): Size {
  return { width: BOX_WIDTH, height: BOX_HEAD + FACT_LINE * Math.max(1, facts.length) };
}

// The label of an edge: its plan step numbers (if any) and name, then one line per change.
export function edgeLabelSize(name: string, add: readonly string[], del: readonly string[], steps: readonly number[] = []): Size {
  const badge = steps.length > 0 ? 14 + NAME_CHAR * steps.join(', ').length : 0;
  const first = badge + NAME_CHAR * name.length;
  const changes = [...add, ...del].map((f) => FACT_CHAR * (f.length + 2));  // "+ " / "− "
  const width = Math.ceil(Math.min(LABEL_MAX, Math.max(LABEL_MIN, first, ...changes) + LABEL_PAD));
  return { width, height: LABEL_PAD + LABEL_LINE * (1 + add.length + del.length) };
}

export function overlaps(a: Rect, b: Rect, margin = 0): boolean {
  return a.x < b.x + b.width + margin && b.x < a.x + a.width + margin &&
    a.y < b.y + b.height + margin && b.y < a.y + a.height + margin;
}

export interface LabelRequest { id: string; source: string; target: string; size: Size }

// Places each edge label (in the order given, so the result is deterministic)
// as close as it can to the middle of its edge, between the source box's right
// side and the target box's left side where the edge leaves and enters, so that
// it overlaps no box and no label placed before it: it tries the middle, then
// steps away from it up and down, then sideways. Returns top-left rectangles.
export function placeLabels(boxes: ReadonlyMap<string, Rect>, edges: readonly LabelRequest[]): Map<string, Rect> {
  const placed = new Map<string, Rect>();
  const taken: Rect[] = [...boxes.values()];
  for (const edge of edges) {
    const from = boxes.get(edge.source);
    const to = boxes.get(edge.target);
    if (!from || !to) continue;
    const { width, height } = edge.size;
    let cx = (from.x + from.width + to.x) / 2;
    let cy = (from.y + from.height / 2 + to.y + to.height / 2) / 2;
    if (edge.source === edge.target) { cx = from.x + from.width / 2; cy = from.y - height / 2 - GAP; }
    const at = (dx: number, dy: number): Rect => ({ x: cx + dx - width / 2, y: cy + dy - height / 2, width, height });
    const free = (r: Rect) => !taken.some((t) => overlaps(r, t, GAP));
    let best: Rect | null = null;
    const step = Math.max(8, Math.round(height / 2));
    search: for (let ring = 0; ring <= 12; ring++) {
      const dxs = ring === 0 ? [0] : [-ring * 40, ring * 40];
      for (const dx of dxs) {
        for (let k = 0; k <= 60; k++) {
          const dy = (k % 2 === 0 ? 1 : -1) * Math.ceil(k / 2) * step;
          const candidate = at(dx, dy);
          if (free(candidate)) { best = candidate; break search; }
        }
      }
    }
    const rect = best ?? at(0, 0);
    placed.set(edge.id, rect);
    taken.push(rect);
  }
  return placed;
}

// Every pair of rectangles that overlap (for tests and the e2e check).
export function overlappingPairs(rects: readonly { id: string; rect: Rect }[]): [string, string][] {
  const pairs: [string, string][] = [];
  for (let i = 0; i < rects.length; i++) {
    for (let j = i + 1; j < rects.length; j++) {
      if (overlaps(rects[i].rect, rects[j].rect)) pairs.push([rects[i].id, rects[j].id]);
    }
  }
  return pairs;
}
