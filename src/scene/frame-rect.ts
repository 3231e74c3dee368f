/**
 * Screen rectangles read at most once per animation frame. Reading a box's position after the DOM
 * was written forces the browser to lay the page out there and then; a drag writes the DOM on
 * every move (handles, live numbers), so reading afresh in each pointer event and again in the
 * render loop forced a layout or two in every frame. A read stays valid until the browser has
 * painted the next frame (the frame's own writes are laid out by then), so the first read of a
 * frame, made before its writes, serves the pointer events and the render loop alike. The stage
 * checks its boxes again once nothing changes any more and redraws if a panel moved.
 */
let stamp = 0;
let ticking = false;
let afterPaint: MessagePort | null = null;
const postAfterPaint = (): void => afterPaint?.postMessage(null);

function tick(): void {
  stamp++;
  ticking = false;
}

/** The current frame's number; it moves on after the next frame is painted. */
function frameStamp(): number {
  if (!ticking) {
    ticking = true;
    if (!afterPaint) {
      const channel = new MessageChannel();
      channel.port1.onmessage = tick;
      afterPaint = channel.port2;
    }
    // A message posted from an animation frame callback arrives after that frame's paint.
    requestAnimationFrame(postAfterPaint);
  }
  return stamp;
}

/** A cached getBoundingClientRect of one element, valid for the current frame. */
export class FrameRect {
  private rect: DOMRect | null = null;
  private at = -1;

  constructor(private readonly el: Element) {}

  get(): DOMRect {
    const now = frameStamp();
    if (!this.rect || this.at !== now) {
      this.rect = this.el.getBoundingClientRect();
      this.at = now;
    }
    return this.rect;
  }
}
