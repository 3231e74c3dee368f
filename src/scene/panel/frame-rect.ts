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

/**
 * The current animation frame's time (document.timeline: the same for every callback of one frame,
 * new in the next). The paint stamp alone is not enough: its message is posted from the next
 * frame's callbacks, and under load Chrome runs a frame before a waiting message. A panel resized
 * after frame N's read (its ResizeObserver refits the camera and asks for frame N + 1) was then
 * drawn in frame N + 1 into the box read in frame N, and the check after it read the same box: the
 * picture stayed up to the resize's size away from the handles (they follow the box in %).
 */
function frameTime(): number {
  const t = document.timeline?.currentTime;
  return typeof t === 'number' ? t : -1;
}

/** A cached getBoundingClientRect of one element, valid for the current frame. */
export class FrameRect {
  private rect: DOMRect | null = null;
  private at = -1;
  private atTime = -1;

  constructor(private readonly el: Element) {}

  get(): DOMRect {
    const now = frameStamp();
    const time = frameTime();
    if (!this.rect || this.at !== now || this.atTime !== time) {
      this.rect = this.el.getBoundingClientRect();
      this.at = now;
      this.atTime = time;
    }
    return this.rect;
  }
}
