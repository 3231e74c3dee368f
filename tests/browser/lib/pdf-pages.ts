import { inflateSync } from 'node:zlib';

/** One image drawn on a PDF page: its size in pixels and how much of it differs from its first pixel. */
export interface PdfImage {
  width: number;
  height: number;
  /** Fraction (0..1) of sampled pixels unlike the first: 0 for a blank picture. */
  varied: number;
}

/**
 * The pages of a PDF as Chromium (Skia) writes it, and the images each one draws, found through its
 * XObjects (and the forms they hold). Skia writes plain objects and Flate-encoded RGB images
 * without predictors, so a few regular expressions and zlib read it: no PDF library needed.
 */
export function pdfPages(pdf: Buffer): PdfImage[][] {
  const text = pdf.toString('latin1');
  const objects = new Map<number, string>();
  for (const m of text.matchAll(/(\d+) 0 obj\s*([\s\S]*?)endobj/g)) objects.set(Number(m[1]), m[2]!);
  const xobjects = (body: string): number[] => {
    const dict = /\/XObject <<([\s\S]*?)>>/.exec(body.split('stream')[0]!)?.[1] ?? '';
    return [...dict.matchAll(/(\d+) 0 R/g)].map((m) => Number(m[1]));
  };
  const pages: PdfImage[][] = [];
  for (const body of objects.values()) {
    if (!/\/Type \/Page\b/.test(body)) continue;
    const images: PdfImage[] = [];
    const todo = xobjects(body);
    const seen = new Set<number>();
    while (todo.length) {
      const id = todo.pop()!;
      const o = objects.get(id);
      if (!o || seen.has(id)) continue;
      seen.add(id);
      if (o.includes('/Subtype /Form')) todo.push(...xobjects(o));
      else if (o.includes('/Subtype /Image')) images.push(image(o));
    }
    pages.push(images);
  }
  return pages;
}

function image(o: string): PdfImage {
  const width = Number(/\/Width (\d+)/.exec(o)?.[1] ?? 0);
  const height = Number(/\/Height (\d+)/.exec(o)?.[1] ?? 0);
  let varied = NaN; // not decodable here (another filter or colour layout)
  const start = /stream\r?\n/.exec(o);
  if (
    start &&
    o.includes('/FlateDecode') &&
    !o.includes('/DecodeParms') &&
    o.includes('/BitsPerComponent 8')
  ) {
    const from = start.index + start[0].length;
    const length = Number(/\/Length (\d+)>>/.exec(o)?.[1] ?? o.length - from);
    const raw = inflateSync(Buffer.from(o.slice(from, from + length), 'latin1'));
    const channels = Math.round(raw.length / (width * height)) || 1;
    let differ = 0;
    let samples = 0;
    for (let i = 0; i + channels <= raw.length; i += channels * 97) {
      samples++;
      for (let c = 0; c < channels; c++) {
        if (raw[i + c] !== raw[c]) {
          differ++;
          break;
        }
      }
    }
    varied = samples ? differ / samples : 0;
  }
  return { width, height, varied };
}
