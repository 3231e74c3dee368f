// The drag of `npm run perf` (desk and phone alike): the first visible handle is held and moved
// round an ellipse for `ms` while `intervals(page, ms)` records the frame intervals.

/**
 * Drags the first of `handles` (a Playwright locator) round an ellipse of radii `rx`, `ry` CSS px
 * (starting and ending where it was grabbed) for `ms`, and returns the frame intervals measured
 * meanwhile; an empty list when the slide has no handle. `scroll`: bring the handle into view
 * first (a reflowed page scrolls).
 */
export async function dragRound(page, handles, { ms, rx, ry, intervals, scroll = false }) {
  const handle = handles.first();
  if ((await handle.count()) === 0) return [];
  if (scroll) await handle.scrollIntoViewIfNeeded();
  const box = await handle.boundingBox();
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  const measuring = intervals(page, ms);
  const start = Date.now();
  while (Date.now() - start < ms) {
    const a = ((Date.now() - start) / ms) * Math.PI * 2;
    await page.mouse.move(cx + rx * Math.sin(a), cy + ry * (1 - Math.cos(a)));
  }
  const drag = await measuring;
  await page.mouse.up();
  return drag;
}
