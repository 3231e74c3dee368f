import type { ParamSpec } from './params';
import type { Slide } from './types';
import title from './title';
import keyframing from './keyframing';

/**
 * The lecture in order. Ids are fixed by the issues and deep-linked from course pages: never rename.
 */
export const slides: readonly Slide<ParamSpec>[] = [title, keyframing] as unknown as readonly Slide<ParamSpec>[];
