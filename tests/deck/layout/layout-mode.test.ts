import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  layoutMode,
  MIN_PROJECTOR_SCALE,
  projectorScale,
  revealScale,
} from '../../../src/deck/layout/layout-mode';

describe('projectorScale', () => {
  it('is 1 less the margin for the design size, and the smaller of the two fits', () => {
    expect(projectorScale(1920, 1080, 0)).toBe(1);
    expect(projectorScale(1920, 1080, 0.04)).toBeCloseTo(0.96, 15);
    expect(projectorScale(1920, 2000, 0)).toBe(1); // width-bound
    expect(projectorScale(4000, 540, 0)).toBe(0.5); // height-bound
  });
});

describe('layoutMode', () => {
  it('keeps the projector slide on 16:9 screens large enough to read it', () => {
    expect(layoutMode(1920, 1080, 'deck')).toBe('projector');
    expect(layoutMode(1366, 768, 'deck')).toBe('projector');
    expect(layoutMode(1280, 720, 'deck')).toBe('projector');
    expect(layoutMode(3840, 2160, 'deck')).toBe('projector');
    expect(layoutMode(1600, 1200, 'deck')).toBe('projector'); // a 4:3 projector, scale 0.8
  });

  it('reflows phones, tablets and narrow or tall embed frames', () => {
    expect(layoutMode(390, 844, 'deck')).toBe('reflow');
    expect(layoutMode(844, 390, 'deck')).toBe('reflow'); // a phone turned: scale 0.35
    expect(layoutMode(768, 1024, 'deck')).toBe('reflow');
    expect(layoutMode(1024, 768, 'deck')).toBe('reflow'); // scale 0.51: 24 px text at 12 px
    expect(layoutMode(360, 640, 'embed', 0.02)).toBe('reflow');
    expect(layoutMode(760, 428, 'embed', 0.02)).toBe('reflow');
    expect(layoutMode(1080, 1920, 'deck')).toBe('reflow'); // a monitor turned upright
  });

  it('reflows a window far from 16:9 even when large', () => {
    expect(layoutMode(2000, 2000, 'deck')).toBe('reflow');
    expect(layoutMode(2400, 2100, 'deck')).toBe('reflow');
  });

  it('never reflows the speaker view or print', () => {
    expect(layoutMode(390, 844, 'speaker')).toBe('projector');
    expect(layoutMode(390, 844, 'print')).toBe('projector');
  });

  it('keeps the projector layout for a window not laid out yet', () => {
    for (const [w, h] of [
      [0, 0],
      [0, 800],
      [NaN, 800],
      [Infinity, 800],
      [-1, 5],
    ] as const)
      expect(layoutMode(w, h, 'deck')).toBe('projector');
  });

  it('reflows exactly when the smallest text would render under 14 px (or the window is tall)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 200, max: 4000 }), fc.integer({ min: 200, max: 3000 }), (w, h) => {
        const s = projectorScale(w, h, 0.04);
        const expected = w / h < 1.2 || 24 * s < 14 ? 'reflow' : 'projector';
        expect(layoutMode(w, h, 'deck')).toBe(expected);
        if (expected === 'projector') expect(s).toBeGreaterThanOrEqual(MIN_PROJECTOR_SCALE);
      }),
      { seed: 20261221, numRuns: 2000 },
    );
  });
});

describe('revealScale (the one-slide runtime lays an embed out with it, as reveal did)', () => {
  const embed = { width: 1920, height: 1080, margin: 0.02, minScale: 0.05, maxScale: 4 };
  it("is reveal's fit rounded to hundredths: the figures of embeds reveal laid out", () => {
    // measured under reveal.js 6.0.2 before the runtime replaced it: --slide-scale 0.65 at 1280x720
    expect(revealScale(1280, 720, embed)).toBe(0.65);
    expect(revealScale(1920, 1080 / 0.98, { ...embed, margin: 0 })).toBe(1);
    expect(revealScale(1960, 1102, embed)).toBe(1); // 1960 * 0.98 = 1920.8: a fit of 1.0004 rounds to 1
    expect(revealScale(960, 540, embed)).toBe(0.49);
  });
  it('is clamped to [minScale, maxScale]', () => {
    expect(revealScale(10, 10, embed)).toBe(0.05);
    expect(revealScale(100000, 100000, embed)).toBe(4);
  });
  it('is the unrounded projector scale to within half a hundredth, in range', () => {
    fc.assert(
      fc.property(fc.integer({ min: 200, max: 5000 }), fc.integer({ min: 200, max: 3000 }), (w, h) => {
        const exact = projectorScale(w, h, 0.02);
        const s = revealScale(w, h, embed);
        expect(Math.abs(s - exact)).toBeLessThanOrEqual(0.005 + 1e-12);
        expect(Math.round(s * 100)).toBeCloseTo(s * 100, 9);
      }),
      { seed: 20261221, numRuns: 1000 },
    );
  });
});
