import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Group,
  InstancedMesh,
  Mesh,
  MeshBasicMaterial,
  Points,
  Scene,
} from 'three';
import { describe, expect, it } from 'vitest';
import { everythingDrawn } from '../../../src/scene/render/warm';

/** A snapshot of what a render would draw: visibility and counts of every object. */
const state = (scene: Scene) => {
  const out: unknown[] = [];
  scene.traverse((o) => {
    const g = (o as Mesh).geometry;
    out.push([
      o.name,
      o.visible,
      g?.drawRange.count ?? null,
      (o as InstancedMesh).isInstancedMesh ? (o as InstancedMesh).count : null,
    ]);
  });
  return out;
};

const scene = (): Scene => {
  const s = new Scene();
  const hiddenGroup = new Group();
  hiddenGroup.name = 'group';
  hiddenGroup.visible = false;
  const line = new Mesh(
    new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array(12), 3)),
    new MeshBasicMaterial(),
  );
  line.name = 'empty line';
  line.geometry.setDrawRange(0, 0);
  const dots = new Points(
    new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array(9), 3)),
  );
  dots.name = 'empty dots';
  dots.geometry.setDrawRange(0, 0);
  const inst = new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), 4);
  inst.name = 'no instances';
  inst.count = 0;
  const shown = new Mesh(new BoxGeometry(), new MeshBasicMaterial());
  shown.name = 'shown';
  shown.geometry.setDrawRange(0, 6);
  hiddenGroup.add(line, dots);
  s.add(hiddenGroup, inst, shown);
  return s;
};

describe('everythingDrawn', () => {
  it('shows every object with something to draw while drawing, and puts each back exactly', () => {
    const s = scene();
    const before = state(s);
    let during: unknown[] = [];
    everythingDrawn(s, () => (during = state(s)));
    expect(during).toEqual([
      ['', true, null, null],
      ['group', true, null, null],
      ['empty line', true, 3, null],
      ['empty dots', true, 1, null],
      ['no instances', true, Infinity, 1],
      ['shown', true, 6, null],
    ]);
    expect(state(s)).toEqual(before);
  });

  it('puts everything back when the draw throws', () => {
    const s = scene();
    const before = state(s);
    expect(() =>
      everythingDrawn(s, () => {
        throw new Error('context lost');
      }),
    ).toThrow('context lost');
    expect(state(s)).toEqual(before);
  });
});
