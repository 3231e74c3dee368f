import type { BufferAttribute } from 'three';

/** A range of an attribute's numbers for three to upload, as BufferAttribute.updateRanges holds them. */
export interface UpdateRange {
  start: number;
  count: number;
}

/**
 * Below this many numbers (16 KB of floats) a buffer is uploaded whole: the copy costs less than a
 * range, for which three allocates at every upload (a sort callback, the list's storage again).
 */
const WHOLE_BELOW = 4096;

/**
 * Upload the first `count` numbers of `attr` on the next draw. A small or full buffer goes without a
 * range (three then uploads all of it and allocates nothing); a part of a large one goes through
 * `range`, an object the caller keeps, as BufferAttribute.addUpdateRange would allocate one per
 * call, and a moving line calls this every frame. three reads the list at upload (a single range
 * stays as it is) and clears it afterwards, so the object is free again by the next call.
 */
export function uploadFirst(attr: BufferAttribute, range: UpdateRange, count: number): void {
  if (attr.updateRanges.length) attr.clearUpdateRanges();
  if (count < attr.array.length && attr.array.length >= WHOLE_BELOW) {
    range.start = 0;
    range.count = count;
    attr.updateRanges.push(range);
  }
  attr.needsUpdate = true;
}
