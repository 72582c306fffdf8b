// The popcard command-line tool for the node and browser tests. POPCARD_CLI picks the binary
// (default build/bin/popcard, which scripts/build makes).
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const cli = process.env.POPCARD_CLI ?? path.join(repoRoot, 'build', 'bin', 'popcard');

/** Runs `popcard ...args`; resolves to {status, stdout, stderr}. */
export function popcard(...args) {
  const run = spawnSync(cli, args, { encoding: 'utf8' });
  return { status: run.status, stdout: run.stdout, stderr: run.stderr };
}
