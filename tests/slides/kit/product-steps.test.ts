import { describe, expect, it } from 'vitest';
import { BEZIER, BEZIER_TO_HERMITE, HERMITE, catmullRom, catmullRomToHermite } from '../../../src/math';
import { partialMatrix, stepEntry, sumTex } from '../../../src/slides/kit/product-steps';

describe('product step-through', () => {
  it('counts entries row by row: the 1st is (1, 1), the 5th (2, 1), the 16th (4, 4)', () => {
    expect(stepEntry(0)).toBeNull();
    expect(stepEntry(1)).toEqual([0, 0]);
    expect(stepEntry(5)).toEqual([1, 0]);
    expect(stepEntry(16)).toEqual([3, 3]);
    expect(stepEntry(17)).toBeNull();
  });
  it('shows the first k entries and dots for the rest', () => {
    const tex = partialMatrix(BEZIER, 6, 'mb', 0);
    expect((tex.match(/\\cdot/g) ?? []).length).toBe(10);
    expect(tex).toContain('\\htmlData{entry=mb-1-1}{-6}');
  });
  it("writes the entry as its four products and the product's value: top-left of H × T(1/2) is −s", () => {
    expect(sumTex(HERMITE, catmullRomToHermite(0.5), catmullRom(0.5), 1, 'M', 2)).toBe(
      'M_{11} = 2.00\\cdot 0.00 + (-2.00)\\cdot 0.00 + 1.00\\cdot (-0.50) + 1.00\\cdot 0.00 = -0.50',
    );
    expect(sumTex(HERMITE, BEZIER_TO_HERMITE, BEZIER, 6, '(M_B)', 0)).toBe(
      '(M_B)_{22} = (-3)\\cdot 0 + 3\\cdot 0 + (-2)\\cdot 3 + (-1)\\cdot 0 = -6',
    );
  });
});
