// Automatic layout of the shipped examples: after "Arrange", no two edge
// labels overlap, no label covers a box, no boxes overlap, and each label stays
// near its edge. The rectangles are those the canvas draws (geometry.ts sizes,
// model.ts placement); e2e/run.mjs checks the same on the real DOM in Chromium.
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parse } from 'yaml';
import { overlappingPairs, placeLabels, stateBoxSize, type Rect } from '../src/geometry';
import { autoLayout, ROW_WIDTH } from '../src/layout';
import { canvasRects, type UseCase } from '../src/model';

const folder = new URL('../../examples/usecases/', import.meta.url);
const examples = readdirSync(folder).filter((f) => f.endsWith('.yaml')).sort();

function allRects(boxes: Map<string, Rect>, labels: Map<string, Rect>) {
  return [...[...boxes].map(([id, rect]) => ({ id: `box:${id}`, rect })), ...[...labels].map(([id, rect]) => ({ id: `label:${id}`, rect }))];
}

const centre = (r: Rect) => ({ x: r.x + r.width / 2, y: r.y + r.height / 2 });

describe('automatic layout', () => {
  it('lays out the shipped examples', () => {
    expect(examples).toEqual(['announcer.yaml', 'charge.yaml', 'reminder.yaml', 'search.yaml', 'videocall-checkpoint-reachieve.yaml',
      'videocall-checkpoint.yaml', 'videocall-hospital.yaml', 'videocall.yaml']);
  });

  for (const name of examples) {
    it(`${name}: no label overlaps a label or a box, and labels stay by their edges`, () => {
      const model = autoLayout(parse(readFileSync(new URL(name, folder), 'utf8')) as UseCase);
      const { boxes, labels } = canvasRects(model);
      expect(labels.size).toBe(model.actions?.length);
      expect(overlappingPairs(allRects(boxes, labels))).toEqual([]);
      for (const edge of model.actions ?? []) {
        const from = centre(boxes.get(edge.source)!);
        const to = centre(boxes.get(edge.target)!);
        const at = centre(labels.get(edge.id)!);
        // Within the band spanned by the two boxes, give or take a box height.
        expect(at.x).toBeGreaterThanOrEqual(Math.min(from.x, to.x) - 240);
        expect(at.x).toBeLessThanOrEqual(Math.max(from.x, to.x) + 240);
        expect(Math.abs(at.y - (from.y + to.y) / 2)).toBeLessThan(Math.abs(from.y - to.y) / 2 + 400);
      }
    });

    it(`${name}: still no overlap with the plan's step numbers on the labels`, () => {
      const model = autoLayout(parse(readFileSync(new URL(name, folder), 'utf8')) as UseCase);
      const steps = new Map((model.actions ?? []).map((e, i) => [e.id, [i, i + 10]]));
      const { boxes, labels } = canvasRects(model, steps);
      expect(overlappingPairs(allRects(boxes, labels))).toEqual([]);
    });
  }
});

// A chain of n boxes, each robot_at its own point, joined by move arrows (the newcomer's 11-box row).
function chain(n: number): UseCase {
  const ids = Array.from({ length: n }, (_, i) => `s${i}`);
  return {
    name: 'chain', types: [{ name: 'point' }], objects: ids.map((id) => ({ name: `p_${id}`, type: 'point' })),
    predicates: [{ name: 'robot_at', parameters: ['point'] }],
    states: ids.map((id) => ({ id, label: id, facts: [`(robot_at p_${id})`] })),
    actions: ids.slice(1).map((id, i) => ({ id: `e${i}`, name: 'move', source: ids[i], target: id })),
  };
}

describe('automatic layout of a long chain', () => {
  for (const n of [11, 12, 25]) {
    it(`${n} boxes wrap into rows no wider than a screen, read in order, with nothing overlapping`, () => {
      const model = autoLayout(chain(n));
      const { boxes, labels } = canvasRects(model);
      const xs = [...boxes.values()].map((r) => r.x);
      const width = Math.max(...[...boxes.values()].map((r) => r.x + r.width)) - Math.min(...xs);
      expect(width).toBeLessThanOrEqual(ROW_WIDTH);
      const rows = new Set([...boxes.values()].map((r) => r.y));
      expect(rows.size).toBeGreaterThan(1);
      // Like lines of text: each next box is to the right on the same row, or on a lower row.
      for (let i = 1; i < n; i++) {
        const a = boxes.get(`s${i - 1}`)!;
        const b = boxes.get(`s${i}`)!;
        expect(b.y > a.y || (b.y === a.y && b.x > a.x)).toBe(true);
      }
      expect(overlappingPairs(allRects(boxes, labels))).toEqual([]);
    });
  }

  it('leaves a short chain on one row', () => {
    const model = autoLayout(chain(4));
    expect(new Set((model.states ?? []).map((s) => s.position!.y)).size).toBe(1);
  });
});

describe('label placement', () => {
  const box = (x: number, y: number): Rect => ({ x, y, ...stateBoxSize(['(a)']) });
  const size = { width: 120, height: 40 };

  it('puts a lone label in the middle of its edge', () => {
    const boxes = new Map([['a', box(0, 0)], ['b', box(500, 0)]]);
    const label = placeLabels(boxes, [{ id: 'e', source: 'a', target: 'b', size }]).get('e')!;
    expect(centre(label)).toEqual({ x: 360, y: centre(boxes.get('a')!).y });
  });

  it('separates the labels of two edges between the same boxes, and a return edge', () => {
    const boxes = new Map([['a', box(0, 0)], ['b', box(500, 0)]]);
    const labels = placeLabels(boxes, [
      { id: 'e1', source: 'a', target: 'b', size },
      { id: 'e2', source: 'a', target: 'b', size },
      { id: 'back', source: 'b', target: 'a', size },
    ]);
    expect(overlappingPairs(allRects(boxes, labels))).toEqual([]);
    expect(centre(labels.get('e1')!).y).not.toEqual(centre(labels.get('e2')!).y);
  });

  it('moves a label off a box that sits in the middle of a long edge', () => {
    const boxes = new Map([['a', box(0, 0)], ['mid', box(300, 0)], ['c', box(600, 0)]]);
    const labels = placeLabels(boxes, [{ id: 'long', source: 'a', target: 'c', size }]);
    expect(overlappingPairs(allRects(boxes, labels))).toEqual([]);
  });

  it('gives the same answer twice (deterministic)', () => {
    const model = autoLayout(parse(readFileSync(new URL('videocall-hospital.yaml', folder), 'utf8')) as UseCase);
    expect([...canvasRects(model).labels]).toEqual([...canvasRects(model).labels]);
  });
});
