import { describe, expect, it } from 'vitest';
import { rungeFit } from '../../../src/math';
import { wiggleAnswer } from '../../../src/slides/lagrange-wiggle/mount';

describe('wiggleAnswer', () => {
  it('n = 2: on the flanks at ±0.40, about the spline’s error, no wiggle yet (not "near the ends")', () => {
    const text = wiggleAnswer(rungeFit(2));
    expect(text).toMatch(
      /^P2 goes wrong on the bell's sides, between the knots \(x = ±0\.4[01]\): error 0\.65\./,
    );
    expect(text).toContain("about the spline's error (0.60)");
    expect(text).not.toContain('near the ends');
  });

  it('n = 8: near the ends, in the flat region, many times the spline’s error', () => {
    const f = rungeFit(8);
    const text = wiggleAnswer(f);
    expect(text).toContain('P8 goes wrong near the ends, in the flat region (x = ±0.92): error 1.05.');
    expect(text).toContain(`${Math.round(f.ratio)}× the spline's error`);
  });

  it('n = 3: at the peak, where both miss it alike', () => {
    expect(wiggleAnswer(rungeFit(3))).toMatch(/^P3 goes wrong at the peak \(x = 0\)/);
  });
});
