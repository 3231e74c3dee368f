import { catalogueOf } from '../catalogue-of';

/**
 * The zh-TW catalogue: every `text.zh-TW.ts` of src/ (the slides' titles and notes, the kit's, the
 * scene's, the deck's and the study view's words), one chunk fetched only when zh-TW is shown. The
 * demos' words come with each demo (`<id>/demo-text.zh-TW.ts`, slides/index.ts).
 */
export default catalogueOf(
  import.meta.glob<object>('/src/**/text.zh-TW.ts', { eager: true, import: 'default' }),
);
