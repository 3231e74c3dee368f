import type { Clock } from '../../scene/render/clock';
import type { Panel } from '../../scene/panel/panel';

/**
 * Keep a panel's text alternative current without flooding a screen reader: a text that names the
 * running t would change on every tick of a playing clock. The panel is described whenever the clock
 * is still (paused, stopped at the end, scrubbed or stepped while paused) and whenever the slide calls
 * the returned function (its params listener: the state changed); never on the ticks of a playing clock.
 */
export function describeWhenStill(clock: Clock, panel: Panel, text: (t: number) => string): () => void {
  const now = (): void => panel.describe(text(clock.t));
  const ifStill = (): void => {
    if (!clock.playing) now();
  };
  clock.onState(ifStill);
  clock.onTick(ifStill);
  return now;
}
