import { type Clock, SPEEDS } from '../../scene/render/clock';
import { el } from './layout';
import './clock-bar.css';
import kitText from './text';

/**
 * Visible controls for a slide's clock: play/pause, scrub, loop, speed. The keys K (play),
 * J and L (step) do the same from the keyboard without clashing with the deck's keys.
 */
export function clockBar(parent: HTMLElement, clock: Clock, label = 't'): HTMLElement {
  const bar = el('div', 'clock-bar', parent);
  bar.setAttribute('data-prevent-swipe', '');
  const play = el('button', 'clock-play', bar);
  play.type = 'button';
  const scrubId = `clock-${Math.random().toString(36).slice(2, 8)}`;
  const lab = el('label', 'clock-label', bar, label);
  lab.htmlFor = scrubId;
  const scrub = el('input', 'clock-scrub', bar);
  scrub.type = 'range';
  scrub.id = scrubId;
  scrub.min = '0';
  scrub.max = '1';
  scrub.step = '0.001';
  const value = el('output', 'clock-value', bar);
  const loopLabel = el('label', 'clock-loop', bar);
  const loop = el('input', '', loopLabel);
  loop.type = 'checkbox';
  el('span', '', loopLabel, kitText.clock.loop);
  const speed = el('select', 'clock-speed', bar);
  speed.setAttribute('aria-label', kitText.clock.speed);
  for (const s of SPEEDS) {
    const o = el('option', '', speed, `${s}×`);
    o.value = String(s);
  }
  const show = (): void => {
    play.textContent = clock.playing ? kitText.clock.pause : kitText.clock.play;
    play.setAttribute('aria-label', clock.playing ? kitText.clock.pauseAria : kitText.clock.playAria);
    loop.checked = clock.loop;
    speed.value = String(clock.speed);
  };
  let shown = '';
  const showT = (t: number): void => {
    if (scrub.valueAsNumber !== t) scrub.value = String(t);
    // The readout changes every few frames, not every frame: touch the DOM only then.
    const text = `${label} = ${t.toFixed(2)}`;
    if (text === shown) return;
    shown = text;
    value.textContent = text;
    scrub.setAttribute('aria-valuetext', text);
  };
  play.addEventListener('click', () => clock.toggle());
  scrub.addEventListener('input', () => {
    clock.pause();
    clock.seek(scrub.valueAsNumber);
  });
  loop.addEventListener('change', () => clock.setLoop(loop.checked));
  speed.addEventListener('change', () => clock.setSpeed(Number(speed.value)));
  clock.onState(show);
  clock.onTick(showT);
  show();
  showT(clock.t);
  return bar;
}
