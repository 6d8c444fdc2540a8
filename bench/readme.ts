// `npx tsx bench/readme.ts`: rewrites the speed block of README.md from bench/results.json (the last full `npm run bench`).
import { readFileSync, writeFileSync } from 'node:fs';
import { README_END, README_START, speedTable, type BenchResults } from './readmeTable';

const results = JSON.parse(readFileSync('bench/results.json', 'utf8')) as BenchResults;
const readme = readFileSync('README.md', 'utf8');
const start = readme.indexOf(README_START);
const end = readme.indexOf(README_END);
if (start < 0 || end < start) throw new Error(`README.md has no block between "${README_START}" and "${README_END}".`);
writeFileSync('README.md', `${readme.slice(0, start + README_START.length)}\n${speedTable(results)}\n${readme.slice(end)}`);
console.log(`README.md: speed table of ${results.date} (commit ${results.commit})`);
