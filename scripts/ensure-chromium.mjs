// Makes sure the Chromium that Playwright drives is installed. Playwright's own
// browser download is unavailable here, so e2e uses Debian's package instead.
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';

const executable = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
const missing =
  'Chromium is missing: install the Debian package chromium (sudo apt-get install chromium) or set CHROMIUM_PATH';

/** Runs a command with inherited stdio and exits with its status if it fails. */
function run(command, args) {
  const result = spawnSync(command, args, {
    stdio: 'inherit',
    env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' },
  });
  if (result.status !== 0) {
    console.error(`${command} ${args.join(' ')} failed (status ${result.status ?? result.signal})`);
    process.exit(1);
  }
}

if (existsSync(executable)) process.exit(0);

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
if (!isRoot) {
  console.error(missing);
  process.exit(1);
}

console.log(`${executable} not found; installing the Debian package chromium`);
run('apt-get', ['update']);
run('apt-get', ['install', '-y', 'chromium']);

if (!existsSync(executable)) {
  console.error(`${missing} (apt-get installed chromium, but ${executable} does not exist)`);
  process.exit(1);
}
