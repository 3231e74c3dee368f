import type { ParamSpec, ParamValues } from '../../slides/kit/schema';
import { applyPatch, clampParams, defaults, paramsEqual } from './values';

export type Source = 'local' | 'remote' | 'reset' | 'undo' | 'url';

/**
 * The interactive state of the mounted slide: one plain object, with an undo stack of committed
 * changes. A local change is quantised and stored (applyPatch); values from outside come in
 * through `replace`, already valid (the URL codec) or validated here (`untrusted`: a sync message).
 * Whoever changes it, every listener hears it, with where the change came from.
 */
export class SlideState<S extends ParamSpec> {
  private current: ParamValues<S>;
  private committed: ParamValues<S>;
  private readonly undoStack: ParamValues<S>[] = [];
  private readonly listeners = new Set<(p: ParamValues<S>, source: Source, commit: boolean) => void>();
  /** Undo keeps this many committed changes. */
  static readonly UNDO_DEPTH = 100;

  constructor(
    readonly spec: S,
    initial: ParamValues<S>,
  ) {
    this.current = initial;
    this.committed = initial;
  }

  get values(): ParamValues<S> {
    return this.current;
  }

  get isDefault(): boolean {
    return paramsEqual(this.spec, this.current, defaults(this.spec));
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }

  listen(cb: (p: ParamValues<S>, source: Source, commit: boolean) => void): () => void {
    this.listeners.add(cb);
    return () => this.listeners.delete(cb);
  }

  /** A local change (a control, a drag); `commit` (a drag's end, a key press) makes it an undo step. */
  set(patch: Partial<ParamValues<S>>, commit: boolean, source: Source = 'local'): void {
    const next = applyPatch(this.spec, this.current, patch);
    if (commit && !paramsEqual(this.spec, next, this.committed)) {
      this.undoStack.push(this.committed);
      if (this.undoStack.length > SlideState.UNDO_DEPTH) this.undoStack.shift();
    }
    if (commit) this.committed = next;
    this.current = next;
    this.emit(source, commit);
  }

  /**
   * Take values from outside without making an undo step: from the URL codec (valid already) or,
   * with `untrusted`, anything at all (a message from the other window), validated field by field.
   */
  replace(values: ParamValues<S> | unknown, source: Source, untrusted = false): void {
    const next = untrusted ? clampParams(this.spec, values) : (values as ParamValues<S>);
    if (paramsEqual(this.spec, next, this.current)) return;
    this.current = next;
    this.committed = next;
    this.emit(source, true);
  }

  reset(): void {
    this.set(defaults(this.spec), true, 'reset');
  }

  undo(): boolean {
    const prev = this.undoStack.pop();
    if (!prev) return false;
    this.current = prev;
    this.committed = prev;
    this.emit('undo', true);
    return true;
  }

  private emit(source: Source, commit: boolean): void {
    for (const cb of this.listeners) cb(this.current, source, commit);
  }

  dispose(): void {
    this.listeners.clear();
  }
}
