/**
 * A language's catalogue from its translation files, keyed by namespace: the English file's path
 * under src/ (`/src/slides/keyframing/text.zh-TW.ts` → `slides/keyframing/text`).
 */
export function catalogueOf(files: Readonly<Record<string, object>>): Record<string, object> {
  const out: Record<string, object> = {};
  for (const [path, tr] of Object.entries(files)) {
    const ns = path.replace(/^\/src\//, '').replace(/\.[A-Za-z]{2,3}(-[A-Za-z0-9]+)*\.ts$/, '');
    out[ns] = tr;
  }
  return out;
}
