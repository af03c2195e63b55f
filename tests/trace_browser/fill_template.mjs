// Fills the HTML stepper template with a trace, as fixpipe's C++ trace writer does:
//
//   node fill_template.mjs TEMPLATE.html TRACE.json OUTPUT.html
//
// The placeholder __FIXPIPE_TRACE_JSON__ (which must occur exactly once) is replaced by the JSON
// document with every "</" written as "<\/", so that no string in the trace can close the
// <script> element that holds it ("\/" is a valid JSON escape for "/").
import { readFileSync, writeFileSync } from 'node:fs';

const [templatePath, tracePath, outputPath] = process.argv.slice(2);
if (!templatePath || !tracePath || !outputPath) {
  console.error('usage: node fill_template.mjs TEMPLATE.html TRACE.json OUTPUT.html');
  process.exit(2);
}
const PLACEHOLDER = '__FIXPIPE_TRACE_JSON__';
const template = readFileSync(templatePath, 'utf8');
const parts = template.split(PLACEHOLDER);
if (parts.length !== 2) {
  console.error(`${templatePath}: the placeholder ${PLACEHOLDER} occurs ${parts.length - 1} times, not once`);
  process.exit(1);
}
const json = readFileSync(tracePath, 'utf8');
JSON.parse(json); // a clear error here rather than a broken page
writeFileSync(outputPath, parts[0] + json.trim().split('</').join('<\\/') + parts[1]);
