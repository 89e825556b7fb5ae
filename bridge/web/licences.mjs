// Writes dist/LICENSES.txt: the licence of every package bundled into dist/twin.js, in full.
// urdf-loader's npm package carries no LICENSE file: its README's licence section (the
// copyright notice) and the Apache-2.0 text it names (licences/Apache-2.0.txt) stand for it.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';

const bundled = ['three', 'urdf-loader'];
let out = 'The twin page (dist/twin.js) bundles these npm packages, at the versions of package-lock.json.\n';
for (const name of bundled) {
  const dir = `node_modules/${name}`;
  const pkg = JSON.parse(readFileSync(`${dir}/package.json`, 'utf8'));
  let text;
  if (existsSync(`${dir}/LICENSE`)) {
    text = readFileSync(`${dir}/LICENSE`, 'utf8').trim();
  } else {
    const readme = readFileSync(`${dir}/README.md`, 'utf8');
    const notice = readme.slice(readme.indexOf('# LICENSE')).replace('# LICENSE', '').trim();
    if (pkg.license !== 'Apache-2.0' || !notice) throw new Error(`${name}: no licence text to ship`);
    text = `${notice}\n\n${readFileSync('licences/Apache-2.0.txt', 'utf8').trim()}`;
  }
  out += `\n==== ${name} ${pkg.version} (${pkg.license}) ====\n\n${text}\n`;
}
out += '\n==== the page script itself (bridge/web/src) ====\n\nMIT OR Apache-2.0, as the rest of twinsync.\n';
writeFileSync('dist/LICENSES.txt', out);
