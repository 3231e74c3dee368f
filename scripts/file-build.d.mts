import type { Plugin } from 'vite';

/** The classic-script build of the deck for file:// (dist/file/), and its loader in index.html. */
export function fileProtocolBuild(plugins?: Plugin[]): Plugin;
