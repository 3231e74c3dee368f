import { clampParams, defaults, type ParamSpec, type ParamValues, paramsEqual } from '../slides/params';

export type Source = 'local' | 'remote' | 'reset' | 'undo' | 'url';

/**
 * The interactive state of the mounted slide: one plain object, validated on every write,
 * with an undo stack of committed changes. Whoever changes it, every listener hears it.
 */
export class SlideState<S extends ParamSpec> {
  private current: ParamValues<S>;
  private committed: ParamValues<S>;
  private readonly undoStack: ParamValues<S>[] = [];
  private readonly listeners = new Set<(p: ParamValues<S>, source: Source) => void>();

  constructor(
    readonly spec: S,
    initial: unknown,
  ) {
    this.current = clampParams(spec, initial);
    this.committed = this.current;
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

  listen(cb: (p: ParamValues<S>, source: Source) => void): () => void {
    this.listeners.add(cb);
    return () => this.listeners.delete(cb);
  }

  set(patch: Partial<ParamValues<S>>, commit: boolean, source: Source = 'local'): void {
    const next = clampParams(this.spec, { ...this.current, ...patch });
    if (commit && !paramsEqual(this.spec, next, this.committed)) {
      this.undoStack.push(this.committed);
      if (this.undoStack.length > 100) this.undoStack.shift();
    }
    if (commit) this.committed = next;
    this.current = next;
    this.emit(source);
  }

  /** Take values from outside (the other window, the URL) without making an undo step. */
  replace(values: unknown, source: Source): void {
    const next = clampParams(this.spec, values);
    if (paramsEqual(this.spec, next, this.current)) return;
    this.current = next;
    this.committed = next;
    this.emit(source);
  }

  reset(): void {
    this.set(defaults(this.spec), true, 'reset');
  }

  undo(): boolean {
    const prev = this.undoStack.pop();
    if (!prev) return false;
    this.current = prev;
    this.committed = prev;
    this.emit('undo');
    return true;
  }

  private emit(source: Source): void {
    for (const cb of this.listeners) cb(this.current, source);
  }

  dispose(): void {
    this.listeners.clear();
  }
}
