/**
 * The XML reader's one-pass fast path builds exactly the tree of the checked path (validator,
 * then fast-xml-parser), and steps aside for every file the checked path refuses, so that the
 * errors keep the checked path's messages.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { OskInputError } from '../worker/kernel/errors.js';
import { readXmlTree, type XNode } from '../worker/kernel/xml-reader.js';
import { rng } from './helpers/rng.js';

const ROOT = new URL('..', import.meta.url).pathname;
const xmlFiles = (dir: string): string[] =>
  readdirSync(join(ROOT, dir), { withFileTypes: true, recursive: true })
    .filter((e) => e.isFile() && e.name.endsWith('.xml') && !e.parentPath.includes('/bad'))
    .map((e) => join(e.parentPath, e.name));
const INPUTS = [...xmlFiles('tests/fixtures'), ...xmlFiles('work')];

type Outcome = { tree: XNode | undefined } | { error: string };
function outcome(text: string, path: 'fast' | 'checked'): Outcome {
  try {
    return { tree: readXmlTree(text, path) };
  } catch (e) {
    if (!(e instanceof OskInputError)) throw e;
    return { error: e.message };
  }
}

/** Where the fast path gives a tree, the checked path gives the same one; counts the trees. */
function expectSameTrees(texts: readonly string[]): number {
  let fastTrees = 0;
  for (const text of texts) {
    const fast = outcome(text, 'fast');
    if ('tree' in fast && fast.tree === undefined) continue;
    const checked = outcome(text, 'checked');
    if (!('tree' in fast)) {
      // Both paths share the checks before the XML (empty file, characters, DOCTYPE).
      expect(checked, text).toEqual(fast);
      continue;
    }
    expect(checked, text).toEqual(fast);
    fastTrees++;
  }
  return fastTrees;
}

describe('XML fast path', () => {
  it('reads every input of the repository, with the checked path\'s tree', () => {
    expect(INPUTS.length).toBeGreaterThan(5);
    const texts = INPUTS.map((f) => readFileSync(f, 'utf8'));
    expect(expectSameTrees(texts)).toBe(texts.length);
    // CRLF line ends, as Windows editors save them.
    expect(expectSameTrees(texts.map((t) => t.replace(/\n/g, '\r\n')))).toBe(texts.length);
  });

  it('joins text around comments, normalises newlines and decodes entities as the parser does', () => {
    const texts = [
      '<?xml version="1.0" encoding="UTF-8"?>\n<!-- a -- b -->\n<r a=\'1\' b = "x&amp;y&#65;">\r\n t1 <!-- c --> t2\r<c/>  <d x="1"/>tail&lt;&#x42;\n</r>\n<!-- end -->\n',
      '<r>  <!--x-->  <a>   </a> <b>v</b></r>',
      '<r><a\n  name="n"\r\n  value="l1\r\nl2"\t/></r>',
    ];
    expect(expectSameTrees(texts)).toBe(texts.length);
  });

  it('steps aside for what the checked path refuses or reads differently', () => {
    const aside = [
      '<r><![CDATA[x]]></r>',
      '<r><?pi x?></r>',
      '<r a="1" a="2"/>',
      '<r a="1"b="2"/>',
      '<r a=1/>',
      '<r>&nbsp;</r>',
      '<r>&#0;</r>',
      '<r>a]]>b</r>',
      '<r></s>',
      '<r>',
      '<r/><s/>',
      '<r/>tail',
      'text<r/>',
      '< r/>',
      '</ r>',
      '<r toString="1"/>',
      '<__proto__/>',
      '<r\u00a0a="1"/>',
      '<r>' + '<a>'.repeat(100) + '</a>'.repeat(100) + '</r>',
    ];
    for (const text of aside) expect(readXmlTree(text, 'fast'), text).toBeUndefined();
  });

  it('agrees with the checked path on 4000 damaged inputs', () => {
    const TOKENS = ['<', '>', '/', '"', "'", '=', ' ', '\t', '\r\n', '\r', '&', '&amp;', '&#x41;', '&#0;', '&x;', ']]>', '<!--', '-->', '<!-- c -->', '<?x?>', '<a>', '</a>', '<b/>', 'name="v"', '\u00e9', '<![CDATA[x]]>'];
    const sources = [readFileSync(join(ROOT, 'tests/fixtures/templates.xml'), 'utf8'), readFileSync(INPUTS.find((f) => f.includes('engine-off-2012'))!, 'utf8')];
    const random = rng(13);
    const texts: string[] = [];
    for (let k = 0; k < 4000; k++) {
      let text = sources[k % sources.length]!;
      for (let d = 1 + Math.floor(random() * 3); d > 0; d--) {
        const at = Math.floor(random() * text.length);
        const cut = random() < 0.3 ? Math.floor(random() * 12) : 0;
        text = text.slice(0, at) + TOKENS[Math.floor(random() * TOKENS.length)] + text.slice(at + cut);
      }
      texts.push(text);
    }
    // The damage mostly breaks the XML, but a good share still reads by the fast path.
    expect(expectSameTrees(texts)).toBeGreaterThan(500);
  });
});
