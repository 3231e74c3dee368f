import { constantSpeed } from '../../math';
import { tex } from '../../scene/formula/formula';
import { color, surface } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { scrubPlot } from '../kit/scrub';
import { fmt, PathRunner, quantityPlot } from '../kit/ease-views';
import { slider } from '../kit/controls';
import { predict } from '../kit/predict';
import { bullets, readout, row, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { copyAs, easingItems } from '../kit/copy-as';

/** The plots run a little before 0 and after 1, where the object stands still, so the jumps show. */
const T_RANGE: [number, number] = [-0.2, 1.2];
/** v(t) of the constant-speed motion on the whole time line: at rest outside [0, 1]. */
function constantVelocityOnLine(t: number): number {
  return t < 0 || t > 1 ? 0 : constantSpeed.velocity(t);
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const runner = new PathRunner(ctx.stage, main, {
    caption: 'Marks at equal time steps are equally spaced',
    runners: [{ color: color('constant') }],
    // Grey marks on the usual grey path vanish: the path is drawn in the grid's lighter grey here.
    pathColor: surface().grid,
    arrows: true,
  });
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.35 });
  clockBar(main, clock);
  const plots = row(main);
  const sPlot = quantityPlot(ctx.stage, plots, 's', { x: T_RANGE, y: [-0.1, 1.1] });
  const vPlot = quantityPlot(ctx.stage, plots, 'v', { x: T_RANGE, y: [-0.1, 1.5] });
  // Many samples so the jump at t = 0 and t = 1 is drawn as a (nearly) vertical step.
  sPlot.fn('s', color('constant'), (t) => constantSpeed.distance(t), 700);
  vPlot.fn('v', color('constant'), constantVelocityOnLine, 700);

  bullets(side, ['Moving at 1 m/s if meters and seconds are the units', 'Too simple to be what we want']);
  tex(side, 's(t) = t, \\quad v(t) = \\frac{ds}{dt} = 1', true);
  slider(side, ctx, 'frames', { label: 'Frames (equal time steps)' });
  const speed = readout(side, 'Units');
  const step = readout(side, 'Step per frame');
  const jump = readout(side, 'Velocity jump at t = 0');
  const { answer } = predict(side, ctx, {
    question: 'What does a real object feel at t = 0?',
    guess: {
      key: 'guess',
      legend: 'Your prediction',
      labels: { nothing: 'Nothing: the speed is constant', jolt: 'A jolt' },
    },
    verdict: (p) =>
      (p.guess === 'jolt' ? 'Right: ' : p.guess === 'nothing' ? 'No: ' : '') +
      'v jumps from 0 to 1 in no time: an infinite acceleration, a jolt at the start and again at the stop. This is why the lecture calls it too simple.',
  });
  answer.append(jump.el);

  const draw = (t: number): void => {
    runner.draw(t);
    sPlot.cursor(t);
    vPlot.cursor(t);
  };
  const update = (): void => {
    const n = ctx.params.frames;
    runner.setProfile(0, constantSpeed, n);
    const ds = constantSpeed.distance(1 / n);
    // s is measured in whole paths: v = 1 is one path per unit of t. In the bullet's units (s in m, t in s)
    // s = t is 1 m/s, and this path of L metres then takes L seconds.
    const L = runner.length;
    speed.set(
      `v = 1 path per unit t; with s in m and t in s, 1 m/s: this ${fmt(L, 2)} m path takes ${fmt(L, 2)} s`,
    );
    step.set(`Δs = 1/${n} = ${fmt(ds, 3)} of the path (${fmt(ds * L, 2)} m) every frame`);
    jump.set(`0 → ${fmt(constantSpeed.velocity(0), 0)} instantly: an abrupt start and stop`);
    runner.panel.describe(
      `Constant speed along a ${fmt(runner.length, 1)} m path: ${n} frames, each moving the same ${fmt(ds * runner.length, 2)} m. ` +
        'The velocity steps from 0 to 1 at t = 0 and back to 0 at t = 1, so the object starts and stops abruptly.',
    );
    draw(clock.t);
  };
  runner.scrub(clock);
  for (const p of [sPlot, vPlot]) scrubPlot(p, clock);
  clock.onTick(draw);
  copyAs(side, () => easingItems(constantSpeed));
  ctx.onParams(update);
  update();
}
