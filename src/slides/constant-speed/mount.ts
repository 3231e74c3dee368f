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
import txt from './demo-text';

/** The plots run a little before 0 and after 1, where the object stands still, so the jumps show. */
const T_RANGE: [number, number] = [-0.2, 1.2];
/** v(t) of the constant-speed motion on the whole time line: at rest outside [0, 1]. */
function constantVelocityOnLine(t: number): number {
  return t < 0 || t > 1 ? 0 : constantSpeed.velocity(t);
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const runner = new PathRunner(ctx.stage, main, {
    caption: txt.caption,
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

  bullets(side, txt.bullets);
  tex(side, 's(t) = t, \\quad v(t) = \\frac{ds}{dt} = 1', true);
  slider(side, ctx, 'frames', { label: txt.frames });
  const speed = readout(side, txt.units);
  const step = readout(side, txt.stepPerFrame);
  const jump = readout(side, txt.jumpAt0);
  const { answer } = predict(side, ctx, {
    question: txt.question,
    guess: {
      key: 'guess',
      legend: txt.prediction,
      labels: txt.guesses,
    },
    verdict: (p) => (p.guess === 'jolt' ? txt.right : p.guess === 'nothing' ? txt.no : '') + txt.answer,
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
    speed.set(txt.unitsValue(fmt(L, 2)));
    step.set(txt.stepValue(n, fmt(ds, 3), fmt(ds * L, 2)));
    jump.set(txt.jumpValue(fmt(constantSpeed.velocity(0), 0)));
    runner.panel.describe(txt.describe(fmt(runner.length, 1), n, fmt(ds * runner.length, 2)));
    draw(clock.t);
  };
  runner.scrub(clock);
  for (const p of [sPlot, vPlot]) scrubPlot(p, clock);
  clock.onTick(draw);
  copyAs(side, () => easingItems(constantSpeed));
  ctx.onParams(update);
  update();
}
