import { originParam } from '../url/origin-param';

/**
 * The origin an embed reports its height to (`?embed&resize=<origin>`): the course page that asked
 * for it, and only that page; the same rule as results (`report.ts`), in `origin-param.ts`.
 */
export function parseResizeOrigin(search: string): string | null {
  return originParam(search, 'resize');
}
