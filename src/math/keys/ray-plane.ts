/**
 * Where the line from `origin` through `through` meets the plane z = `z` (3-D points). Dragging a
 * point at fixed depth in a tilted view: the pointer's ray (from the eye through the point under
 * the pointer) cut with the point's own plane z = const lands exactly under the pointer; keeping
 * the screen plane's x, y and swapping in the old z does not. Null when the line runs parallel to
 * the plane (seen edge-on) or meets it behind `origin` (the plane behind the eye).
 */
export function rayAtZ(
  origin: readonly number[],
  through: readonly number[],
  z: number,
): [number, number, number] | null {
  const [ox = 0, oy = 0, oz = 0] = origin;
  const [dx, dy, dz] = [(through[0] ?? 0) - ox, (through[1] ?? 0) - oy, (through[2] ?? 0) - oz];
  if (![ox, oy, oz, dx, dy, dz, z].every(Number.isFinite)) return null;
  if (Math.abs(dz) < 1e-12 * Math.max(1, Math.hypot(dx, dy))) return null;
  const t = (z - oz) / dz;
  if (t < 0) return null;
  return [ox + t * dx, oy + t * dy, z];
}
