import {
  Color,
  InstancedMesh,
  Matrix4,
  MeshBasicMaterial,
  Quaternion,
  Shape,
  ShapeGeometry,
  Vector2,
  Vector3,
} from 'three';
import { heading, type Curve } from '../../math';

const NO_OFFSET = [0, 0] as const;

/** A pose of a flat object: where it is, how it is turned (radians), how big. */
export interface Pose2 {
  x: number;
  y: number;
  angle?: number;
  scale?: number;
  /** Stretch along the object's own axes (squash and stretch of a bouncing ball). */
  sx?: number;
  sy?: number;
}

/**
 * Copies of one flat shape at many poses in one draw call: the moving object, and its onion-skin
 * in-betweens. Instances beyond `count` are not drawn; matrices are rewritten in place.
 */
export class Silhouettes extends InstancedMesh<ShapeGeometry, MeshBasicMaterial> {
  private readonly m = new Matrix4();
  private readonly q = new Quaternion();
  private readonly v = new Vector3();
  private readonly s = new Vector3();
  private readonly z = new Vector3(0, 0, 1);
  private readonly c = new Color();

  constructor(outline: readonly (readonly [number, number])[], capacity: number, color: string, opacity = 1) {
    const shape = new Shape(outline.map(([x, y]) => new Vector2(x, y)));
    const geometry = new ShapeGeometry(shape);
    // Always in the transparent pass, so copies draw in the order they were added (onion, keys, mover).
    const material = new MeshBasicMaterial({
      color: 0xffffff,
      transparent: true,
      opacity,
      depthWrite: false,
    });
    super(geometry, material, Math.max(1, capacity));
    this.frustumCulled = false;
    this.count = 0;
    this.c.set(color);
    for (let i = 0; i < capacity; i++) this.setColorAt(i, this.c);
  }

  /** Show a copy at each pose (colours per copy optional); `count` takes only the first poses of a longer list. */
  setPoses(poses: readonly Pose2[], colors?: readonly string[], count = poses.length): void {
    const n = Math.min(count, poses.length, this.instanceMatrix.count);
    for (let i = 0; i < n; i++) {
      this.write(i, poses[i]!);
      if (colors?.[i]) this.setColorAt(i, this.c.set(colors[i]!));
    }
    this.count = n;
    this.instanceMatrix.needsUpdate = true;
    if (colors && this.instanceColor) this.instanceColor.needsUpdate = true;
  }

  /**
   * Show one copy only, at `pose`: the moving object of a slide, placed every frame. Builds no list;
   * `pose` may be a scratch object the caller rewrites.
   */
  setPose(pose: Pose2): void {
    this.write(0, pose);
    this.count = 1;
    this.instanceMatrix.needsUpdate = true;
  }

  /**
   * Show one copy only, on `curve` at u, facing the way the curve travels, `scale` big and moved by
   * `offset` (a copy of the path drawn elsewhere): the object that runs along a slide's path.
   */
  setOnCurve(curve: Curve, u: number, scale: number, offset: readonly [number, number] = NO_OFFSET): void {
    curve.atInto(u, this.at);
    const p = this.onCurve;
    p.x = this.at[0]! + offset[0];
    p.y = this.at[1]! + offset[1];
    p.angle = heading(curve, u);
    p.scale = scale;
    this.setPose(p);
  }

  private readonly at = new Float64Array(3);
  private readonly onCurve: Pose2 = { x: 0, y: 0, angle: 0, scale: 1 };

  private write(i: number, p: Pose2): void {
    const k = p.scale ?? 1;
    this.q.setFromAxisAngle(this.z, fin(p.angle ?? 0));
    this.m.compose(
      this.v.set(fin(p.x), fin(p.y), 0),
      this.q,
      this.s.set(k * (p.sx ?? 1), k * (p.sy ?? 1), 1),
    );
    this.setMatrixAt(i, this.m);
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    super.dispose();
  }
}

function fin(v: number): number {
  return Number.isFinite(v) ? v : 0;
}

/** A simple "character": a round body with a pointed nose, so that its turn reads at a glance. */
export const CHARACTER: readonly (readonly [number, number])[] = (() => {
  const pts: [number, number][] = [[0.85, 0]];
  const gap = 0.45; // radians either side of the nose
  for (let i = 0; i <= 28; i++) {
    const a = gap + (i / 28) * (Math.PI * 2 - 2 * gap);
    pts.push([Math.cos(a) * 0.5, Math.sin(a) * 0.5]);
  }
  return pts;
})();
