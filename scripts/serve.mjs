// A built folder served by `vite preview` for the scripts that look at the deck (shot, shots,
// perf, frame-cost): started, waited for, and stopped with its process group.
import { spawn } from 'node:child_process';

/** Serve `dir` on `port` (127.0.0.1); resolves once it answers. */
export async function serve(dir, port) {
  const child = spawn(
    'node_modules/.bin/vite',
    [
      'preview',
      '--bypass-lock',
      '--outDir',
      dir,
      '--port',
      String(port),
      '--strictPort',
      '--host',
      '127.0.0.1',
    ],
    {
      stdio: 'ignore',
      detached: true,
    },
  );
  const url = `http://127.0.0.1:${port}/`;
  for (let i = 0; i < 200; i++) {
    try {
      await fetch(url);
      return { url, stop: () => process.kill(-child.pid) };
    } catch {
      await new Promise((r) => setTimeout(r, 100));
    }
  }
  process.kill(-child.pid);
  throw new Error(`vite preview of ${dir} did not answer on port ${port}`);
}
