import { firstDrawAt, katexReady, takeFrameWork, typesetLog, type SharedRenderer } from '../../scene/host';
import { panelColours } from './ink';
import type { Mounted } from '../state/mount';

/**
 * A read-only window for the browser tests and `npm run perf`: what is mounted, its state, the
 * renderer's memory and draw counts, and a few actions a test needs (play, pause, go to a slide).
 */
export function installProbe(src: {
  shared: SharedRenderer | null;
  current: () => Mounted | null;
  ids: () => string[];
  /** Go to a slide; resolves once its demo is mounted. */
  goTo: (id: string) => Promise<unknown>;
  /** Show a reveal step of the slide on screen (the deck's own step API; 0: no fragment shown). */
  stepTo?: (step: number) => void;
}): void {
  const clocks = (): Mounted['stage']['clocks'] => src.current()?.stage.clocks ?? [];
  const copy = <T>(v: T): T => JSON.parse(JSON.stringify(v)) as T;
  Object.defineProperty(window, '__deck', {
    value: Object.freeze({
      memory: () => ({ ...(src.shared?.renderer?.info.memory ?? { geometries: 0, textures: 0 }) }),
      render: () => ({ ...(src.shared?.renderer?.info.render ?? {}) }),
      slide: () => src.current()?.slide.id ?? null,
      /** The reveal step of the slide on screen (0: no fragment shown), or null while none is mounted. */
      step: () => src.current()?.currentStep ?? null,
      /** How many reveal steps the slide on screen has after its first view (0: none). */
      steps: () => src.current()?.slide.steps ?? 0,
      /** Show reveal step `step` of the slide on screen, as the arrow keys or an embed's Next would. */
      stepTo: (step: number) => src.stepTo?.(step),
      ids: () => src.ids(),
      params: () => (src.current() ? copy(src.current()!.state.values) : null),
      spec: () => (src.current() ? copy(src.current()!.slide.params) : null),
      hasWebGL: () => !!src.shared?.renderer,
      frameWork: () => takeFrameWork(),
      firstDrawAt: () => firstDrawAt(),
      play: () => clocks()[0]?.play(),
      playing: () => clocks().some((c) => c.playing),
      pause: () => clocks().forEach((c) => c.pause()),
      /** The first clock's phase (s into its cycle), the wall time (ms) of the frame it was computed for, its cycle (s). */
      clock: () => {
        const c = clocks()[0];
        return c
          ? {
              phase: c.phase,
              wall: performance.timeOrigin + c.frameAt,
              cycle: c.duration + (c.loop ? c.hold : 0),
              speed: c.speed,
              playing: c.playing,
            }
          : null;
      },
      goTo: (id: string) => src.goTo(id).then(() => undefined),
      /** Colours each panel of the slide shows, drawn now (1 or 0: blank). */
      panelColours: () => (src.current() ? panelColours(src.current()!.stage, src.shared) : []),
      /** Every formula typeset on this page, each frame once, and whether the build had typeset it. */
      formulas: () => typesetLog(),
      /** Resolves once every formula built so far is typeset. */
      typeset: () => katexReady(),
    }),
  });
}
