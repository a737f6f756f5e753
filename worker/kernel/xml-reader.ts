/**
 * Reads an OSK 3.7 input file into a SimConfig, following the Java StAX reader's rules (Java
 * xml/*XMLSectionReader; manual §8). It only checks the file's structure; classes, variables and ports are checked
 * against the model descriptors by the builder. Every problem ends in one OskInputError naming the
 * file, the line and the offending name.
 */
import { XMLParser, XMLValidator } from 'fast-xml-parser';
import type {
  ConnectionConfig,
  LogOutputConfig,
  MeshConfig,
  MeshItemConfig,
  ModelConfig,
  PortEndConfig,
  ProviderSubscriberConfig,
  SimConfig,
  SourcePos,
  VariableConfig,
} from './config.js';
import { OskInputError } from './errors.js';
import { parseJavaInt } from './java-parse.js';
import { parseScalar } from './values.js';

const parseFiniteDouble = (text: string) => parseScalar('double', text) as number;

/** An element with its direct text (whitespace-only pieces dropped, as StAX events are in OSK). */
export interface XNode {
  readonly tag: string;
  readonly attrs: Readonly<Record<string, string>>;
  readonly children: readonly XNode[];
  readonly text: string;
  readonly line: number;
}

type Template = Pick<XNode, 'children' | 'text' | 'line'>;

const MAX_ARRAY_LENGTH = 100_000;

type FxpNode = Record<string | symbol, unknown>;

const PREDEFINED_ENTITIES: ReadonlyMap<string, string> = new Map([
  ['lt', '<'],
  ['gt', '>'],
  ['amp', '&'],
  ['quot', '"'],
  ['apos', "'"],
]);

// Entities are decoded here, not by fast-xml-parser: with DOCTYPE rejected and the parser's own
// entity processing off, no entity can expand to more than one character.
const PARSER = new XMLParser({
  preserveOrder: true,
  captureMetaData: true,
  ignoreAttributes: false,
  attributeNamePrefix: '',
  parseTagValue: false,
  parseAttributeValue: false,
  trimValues: false,
  processEntities: false,
  htmlEntities: false,
  cdataPropName: '#cdata',
});
const META = XMLParser.getMetaDataSymbol() as unknown as symbol;

/** The node's name: fast-xml-parser keeps attributes under ':@' beside it. */
const keyOf = (raw: FxpNode): string => Object.keys(raw).find((k) => k !== ':@')!;
/** Not text, CDATA or a processing instruction such as the XML declaration. */
const isElementKey = (key: string): boolean => !key.startsWith('#') && !key.startsWith('?');

export function readOskXml(text: string, file: string): SimConfig {
  return new OskXmlReader(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text, file).read();
}

/** The element tree of a file by the fast or the checked XML path, for tests that compare them. */
export function readXmlTree(text: string, path: 'fast' | 'checked'): XNode | undefined {
  return new OskXmlReader(text, 'in.xml').tree(path);
}

const UTF16_LE = (b: Uint8Array) => b[0] === 0xff && b[1] === 0xfe;
const UTF16_BE = (b: Uint8Array) => b[0] === 0xfe && b[1] === 0xff;

/**
 * The text of an input file's bytes, as an XML processor decodes them: UTF-8 unless a UTF-16
 * byte-order mark (or "<?" in UTF-16) or the XML declaration's encoding says otherwise.
 * Bytes that are not valid in that encoding, UTF-32 and unknown encodings are refused, naming
 * the encoding, instead of being read as garbage characters.
 */
export function decodeOskXml(bytes: Uint8Array, file: string): string {
  const b = bytes;
  if ((b[0] === 0 && b[1] === 0 && b[2] === 0xfe && b[3] === 0xff) || (UTF16_LE(b) && b[2] === 0 && b[3] === 0)) {
    throw new OskInputError(`${file}: the file is UTF-32 encoded; save it as UTF-8`);
  }
  let encoding = 'utf-8';
  if (UTF16_LE(b) || (b[0] === 0x3c && b[1] === 0 && b[2] === 0x3f && b[3] === 0)) encoding = 'utf-16le';
  else if (UTF16_BE(b) || (b[0] === 0 && b[1] === 0x3c && b[2] === 0 && b[3] === 0x3f)) encoding = 'utf-16be';
  else {
    const head = new TextDecoder('latin1').decode(b.subarray(0, 200));
    const declared = /^(?:\uFEFF|\xEF\xBB\xBF)?<\?xml[^>]*?\sencoding\s*=\s*["']([^"']+)["']/.exec(head)?.[1];
    if (declared !== undefined) encoding = declared.toLowerCase();
  }
  let decoder: TextDecoder;
  try {
    decoder = new TextDecoder(encoding, { fatal: true });
  } catch {
    throw new OskInputError(`${file}: unknown encoding "${encoding}" in the XML declaration (use UTF-8)`);
  }
  try {
    return decoder.decode(b);
  } catch {
    const text = new TextDecoder(encoding).decode(b);
    const bad = text.indexOf('\uFFFD');
    const line = bad < 0 ? 1 : text.slice(0, bad).split('\n').length;
    throw new OskInputError(`${file}:${line}: the file is not valid ${decoder.encoding.toUpperCase()} (wrong encoding? OSK input is UTF-8)`);
  }
}

/** What XML 1.0 does not allow as a character: C0 controls but TAB/LF/CR, lone surrogates, U+FFFE/U+FFFF. */
const FORBIDDEN_CHAR = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]|[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/;

function describeChar(c: string): string {
  const code = c.charCodeAt(0);
  const hex = `U+${code.toString(16).toUpperCase().padStart(4, '0')}`;
  if (code === 0) return `${hex} (NUL)`;
  if (code === 0x1b) return `${hex} (ESC)`;
  if (code < 0x20) return `${hex} (a control character)`;
  if (code >= 0xd800 && code <= 0xdfff) return `${hex} (a lone surrogate)`;
  return `${hex} (a non-character)`;
}

/** An element of the fast path whose end tag is not read yet; `pending` is its text since the last markup. */
interface FastElement {
  readonly tag: string;
  readonly attrs: Record<string, string>;
  readonly children: XNode[];
  text: string;
  pending: string;
  readonly line: number;
}

// The fast path's XML: ASCII names, XML white space only, no '<' or '>' in attribute values.
const NAME = '[A-Za-z_:][\\w.:-]*';
const WS = '[ \\t\\r\\n]';
const QUOTED = `(?:"[^"<>]*"|'[^'<>]*')`;
const XML_DECLARATION = new RegExp(`^<\\?xml(?:${WS}+[A-Za-z]+${WS}*=${WS}*${QUOTED})*${WS}*\\?>`);
/** A comment, an end tag, a start tag (name, attributes, "/"), or text. */
const FAST_TOKEN = new RegExp(`<!--([\\s\\S]*?)-->|</(${NAME})${WS}*>|<(${NAME})((?:${WS}+${NAME}${WS}*=${WS}*${QUOTED})*)${WS}*(/?)>|([^<]+)`, 'y');
const FAST_ATTRIBUTE = new RegExp(`${WS}+(${NAME})${WS}*=${WS}*(?:"([^"]*)"|'([^']*)')`, 'g');
const NOT_BLANK = /[^ \t\r\n]/;
/** An '&' that starts no entity reference decodeEntities knows, or a CDATA end outside CDATA. */
const BAD_TEXT = /&(?!(?:lt|gt|amp|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);)|\]\]>/;
/** fast-xml-parser refuses deeper nesting; it renames or refuses names such as "__proto__" or "toString". */
const MAX_FAST_DEPTH = 100;
const RESERVED_NAME = (name: string): boolean => name in Object.prototype || name === 'prototype';
/** What the parser does to the whole text first (XML's end-of-line handling). */
const normalizeNewlines = (s: string): string => (s.indexOf('\r') < 0 ? s : s.replace(/\r\n?/g, '\n'));

class OskXmlReader {
  private readonly lineStarts: number[] = [0];
  private readonly templates = new Map<string, Template>();
  private readonly kernel: VariableConfig[] = [];
  private readonly timeHandler: VariableConfig[] = [];
  private systemLine: number | undefined;
  private readonly models: ModelConfig[] = [];
  private readonly connections: ConnectionConfig[] = [];
  private readonly providerSubscriber: ProviderSubscriberConfig[] = [];
  private readonly meshes: MeshConfig[] = [];
  private logOutput: LogOutputConfig | undefined;

  constructor(
    private readonly text: string,
    private readonly file: string,
  ) {
    for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) this.lineStarts.push(i + 1);
  }

  read(): SimConfig {
    const root = this.parse();
    for (const section of root.children) this.readSection(section);
    return {
      file: this.file,
      system: { kernel: this.kernel, timeHandler: this.timeHandler, pos: this.pos(this.systemLine ?? root.line) },
      models: this.models,
      connections: this.connections,
      providerSubscriber: this.providerSubscriber,
      meshes: this.meshes,
      ...(this.logOutput && { logOutput: this.logOutput }),
    };
  }

  // ---- XML level -------------------------------------------------------------------------

  private parse(): XNode {
    this.checkText();
    return this.parseFast() ?? this.parseChecked();
  }

  /** The element tree by one path (tests compare them); undefined where the fast path steps aside. */
  tree(path: 'fast' | 'checked'): XNode | undefined {
    this.checkText();
    return path === 'fast' ? this.parseFast() : this.parseChecked();
  }

  /** What neither XML path checks: an empty file, forbidden characters, declarations. */
  private checkText(): void {
    if (this.text.trim() === '') throw new OskInputError(`${this.file}: the input file is empty`);
    const forbidden = FORBIDDEN_CHAR.exec(this.text);
    if (forbidden) {
      const hint = this.text.indexOf('\u0000') >= 0 && /<\u0000|\u0000</.test(this.text) ? '; the file looks UTF-16 encoded without a byte-order mark: save it as UTF-8' : '';
      throw this.error(`character ${describeChar(forbidden[0])} is not allowed in an XML file${hint}`, this.lineOf(forbidden.index));
    }
    // Checked on the raw text, so no declaration can reach the parser, even a commented-out one.
    const decl = /<!(DOCTYPE|ENTITY)/i.exec(this.text);
    if (decl) {
      const message = `DOCTYPE and ENTITY declarations are not allowed in OSK input (found <!${decl[1]})`;
      throw this.error(message, this.lineOf(decl.index));
    }
  }

  /**
   * One pass over a file of the plain XML that OSK input is (an XML declaration, elements with
   * quoted attributes, text, comments), building the tree the checked path builds. Anything
   * else (CDATA, processing instructions, DOCTYPE, unusual names or spacing) and every error
   * return undefined: the checked path then reads the file, and reports its errors.
   * The validator and the parser take ~25 ms of a cold process for a 30 KB input; this ~3 ms.
   */
  private parseFast(): XNode | undefined {
    const s = this.text;
    const open: FastElement[] = [];
    let root: XNode | undefined;
    let i = XML_DECLARATION.exec(s)?.[0].length ?? 0;
    try {
      while (i < s.length) {
        FAST_TOKEN.lastIndex = i;
        const m = FAST_TOKEN.exec(s);
        if (!m) return undefined;
        i = FAST_TOKEN.lastIndex;
        // Indexed, not destructured: a cold process runs this in V8's interpreter.
        const closing = m[2];
        const tag = m[3];
        const text = m[6];
        const top = open[open.length - 1];
        if (m[1] !== undefined) continue; // a comment: the parser joins the text on both sides of it
        if (text !== undefined) {
          if (!top) {
            if (NOT_BLANK.test(text)) return undefined;
          } else if (BAD_TEXT.test(text)) return undefined;
          else top.pending += text;
        } else if (closing !== undefined) {
          if (!top || top.tag !== closing) return undefined;
          this.flushText(top);
          open.pop();
          const node: XNode = { tag: top.tag, attrs: top.attrs, children: top.children, text: top.text, line: top.line };
          const parent = open[open.length - 1];
          if (parent) parent.children.push(node);
          else root = node;
        } else {
          if (root || open.length >= MAX_FAST_DEPTH || RESERVED_NAME(tag!)) return undefined;
          const line = this.lineOf(m.index);
          const attrs: Record<string, string> = Object.create(null) as Record<string, string>;
          const attrText = m[4]!;
          FAST_ATTRIBUTE.lastIndex = 0;
          for (let a = FAST_ATTRIBUTE.exec(attrText); a; a = FAST_ATTRIBUTE.exec(attrText)) {
            const name = a[1]!;
            const raw = a[2] ?? a[3]!;
            if (RESERVED_NAME(name) || Object.hasOwn(attrs, name) || BAD_TEXT.test(raw)) return undefined;
            attrs[name] = this.decodeEntities(normalizeNewlines(raw), line);
          }
          if (top) this.flushText(top);
          const element: FastElement = { tag: tag!, attrs, children: [], text: '', pending: '', line };
          if (m[5]) {
            const node: XNode = { tag: tag!, attrs, children: element.children, text: '', line };
            if (top) top.children.push(node);
            else root = node;
          } else open.push(element);
        }
      }
    } catch (e) {
      if (e instanceof OskInputError) return undefined;
      throw e;
    }
    return open.length === 0 ? root : undefined;
  }

  /** The element's text so far, as the parser hands it over: newlines normalised, entities decoded. */
  private flushText(e: FastElement): void {
    if (e.pending === '') return;
    const piece = this.decodeEntities(normalizeNewlines(e.pending), e.line);
    e.pending = '';
    if (piece.trim() !== '') e.text += piece;
  }

  /** fast-xml-parser's validator (for its well-formedness messages), then its parser. */
  private parseChecked(): XNode {
    const valid = XMLValidator.validate(this.text);
    if (valid !== true) {
      // A truncated file with several open elements gets a JSON list of tag names and line 1.
      const open = /^Invalid '(\[.*\])' found\.$/.exec(valid.err.msg);
      if (open) {
        const tags = (JSON.parse(open[1]!) as string[]).map((t) => `<${t}>`).join(', ');
        throw this.error(`not well-formed XML: the file ends inside unclosed elements ${tags}`, this.lineStarts.length);
      }
      throw this.error(`not well-formed XML: ${valid.err.msg}`, valid.err.line);
    }
    let top: FxpNode[];
    try {
      top = PARSER.parse(this.text) as FxpNode[];
    } catch (e) {
      // E.g. more than 100 nested elements, or names such as "__proto__" that the parser refuses.
      throw new OskInputError(`${this.file}: cannot read the XML: ${e instanceof Error ? e.message : String(e)}`);
    }
    const elements = top.filter((n) => isElementKey(keyOf(n)));
    if (!elements[0]) throw new OskInputError(`${this.file}: no root element`);
    const root = this.toNode(elements[0], 1);
    if (elements[1]) {
      const extra = this.toNode(elements[1], 1);
      throw this.error(`a second root element <${extra.tag}> (the root is <${root.tag}>)`, extra.line);
    }
    // The validator and the parser both let text after the root element pass silently. Comments
    // and PIs are blanked (keeping newlines) so an index in `tail` is still one in the file.
    const rootEnd = this.metaOf(elements[0]).endIndex ?? this.text.length;
    const tail = this.text.slice(rootEnd).replace(/<!--[\s\S]*?-->|<\?[\s\S]*?\?>/g, (m) => m.replace(/[^\n]/g, ' '));
    const junk = tail.search(/\S/);
    if (junk >= 0) throw this.error('text after the root element', this.lineOf(rootEnd + junk));
    return root;
  }

  /** Converts one fast-xml-parser preserveOrder node; `line` is used when it has no metadata. */
  private toNode(raw: FxpNode, line: number): XNode {
    const tag = keyOf(raw);
    const { startIndex } = this.metaOf(raw);
    const nodeLine = startIndex === undefined ? line : this.lineOf(startIndex);
    const attrs: Record<string, string> = Object.create(null) as Record<string, string>;
    for (const [k, v] of Object.entries((raw[':@'] ?? {}) as Record<string, string>)) {
      attrs[k] = this.decodeEntities(v, nodeLine);
    }
    const children: XNode[] = [];
    let text = '';
    for (const item of raw[tag] as FxpNode[]) {
      const key = keyOf(item);
      let piece: string | undefined;
      if (key === '#text') piece = this.decodeEntities(item[key] as string, nodeLine);
      else if (key === '#cdata') piece = ((item[key] as FxpNode[])[0]?.['#text'] as string | undefined) ?? '';
      else if (isElementKey(key)) children.push(this.toNode(item, nodeLine));
      if (piece !== undefined && piece.trim() !== '') text += piece;
    }
    return { tag, attrs, children, text, line: nodeLine };
  }

  private metaOf(raw: FxpNode): { startIndex?: number; endIndex?: number } {
    return (raw[META] as { startIndex?: number; endIndex?: number } | undefined) ?? {};
  }

  private decodeEntities(s: string, line: number): string {
    if (s.indexOf('&') < 0) return s;
    return s.replace(/&([^;&\s]*);?/g, (ref, body: string) => {
      const named = PREDEFINED_ENTITIES.get(body);
      const code = /^#x[0-9a-f]+$/i.test(body)
        ? parseInt(body.slice(2), 16)
        : /^#[0-9]+$/.test(body)
          ? parseInt(body.slice(1), 10)
          : undefined;
      if (ref.endsWith(';') && named !== undefined) return named;
      if (ref.endsWith(';') && code !== undefined && code > 0 && code <= 0x10ffff) {
        const c = String.fromCodePoint(code);
        if (FORBIDDEN_CHAR.test(c)) throw this.error(`character reference "${ref}" stands for ${describeChar(c)}, which is not allowed in an XML file`, line);
        return c;
      }
      const known = '&lt; &gt; &amp; &quot; &apos; and &#N;';
      throw this.error(`invalid or undefined entity reference "${ref}" (only ${known} exist)`, line);
    });
  }

  /**
   * Applies `template="T"` attributes. OSK re-fires a template's stored events just before the
   * element's own start event, so a variable template on <model template="T"> lands on the model
   * before it. That is a defect; here the template's content is inserted as the first children
   * (and text) of the element that names it, which is what such a file means.
   */
  private expandTemplates(node: XNode): XNode {
    const ref = node.attrs['template'];
    const own = node.children.map((c) => this.expandTemplates(c));
    const changed = own.some((c, i) => c !== node.children[i]);
    if (ref === undefined) return changed ? { ...node, children: own } : node;
    const t = this.templates.get(ref);
    if (!t) {
      const hint = 'a template must be defined in <templates> before it is used';
      throw this.error(`unknown template "${ref}" (${hint})`, node.line);
    }
    // The element's own variables replace the template's of the same name (that is what templates are for).
    const ownNames = new Set(own.map((c) => c.attrs['name']).filter((n) => n !== undefined));
    const inherited = t.children.filter((c) => c.attrs['name'] === undefined || !ownNames.has(c.attrs['name']));
    return { ...node, children: [...inherited, ...own], text: t.text + node.text };
  }

  // ---- sections ------------------------------------------------------------------------

  private readSection(raw: XNode): void {
    const kind = raw.tag.toLowerCase();
    // Template definitions are expanded one by one, as each may use the ones before it.
    if (kind === 'templates') return this.readTemplates(raw);
    const section = this.expandTemplates(raw);
    switch (kind) {
      case 'system':
        return this.readSystem(section);
      case 'models':
        return section.children.forEach((m) => this.readModel(m));
      case 'connections':
        return section.children.forEach((c) => this.readConnection(c));
      case 'providersubscribertable':
        return section.children.filter((e) => e.tag === 'entry').forEach((e) => this.readPsEntry(e));
      case 'meshes':
        return section.children.forEach((m) => this.readMesh(m));
      case 'logoutput':
        return this.readLogOutput(section);
      default:
        return; // unknown sections are ignored, as in OSK
    }
  }

  /** Every child of <templates> is a template; templates may use templates defined before them. */
  private readTemplates(section: XNode): void {
    for (const raw of section.children) {
      const name = this.required(raw, 'name', `<${raw.tag}> in <templates>`);
      const prior = this.templates.get(name);
      if (prior) throw this.error(`a template with the name "${name}" already exists (line ${prior.line})`, raw.line);
      const t = this.expandTemplates(raw);
      this.templates.set(name, { children: t.children, text: t.text, line: raw.line });
    }
  }

  private readSystem(section: XNode): void {
    this.systemLine ??= section.line;
    for (const group of section.children) {
      const target =
        group.tag === 'timeHandler'
          ? this.timeHandler
          : group.tag === 'systemDescription' || group.tag === 'simulationControl'
            ? this.kernel
            : undefined;
      if (!target) continue;
      target.push(...this.variables(group.children, `system/${group.tag}`));
      this.checkUnique(target, target === this.kernel ? 'SimKernel' : 'timeHandler');
    }
  }

  private readModel(node: XNode): void {
    const name = this.required(node, 'name', `<${node.tag}> in <models>`);
    const className = this.required(node, 'class', `model "${name}"`);
    const first = this.models.find((m) => m.name === name);
    if (first) throw this.error(`duplicate model name "${name}" (first defined at line ${first.pos.line})`, node.line);
    const variables = this.variables(node.children, `model "${name}"`);
    this.models.push({ name, className, variables, pos: this.pos(node.line) });
  }

  private readConnection(node: XNode): void {
    const name = this.required(node, 'name', `<${node.tag}> in <connections>`);
    const className = this.required(node, 'class', `connection "${name}"`);
    const first = this.connections.find((c) => c.name === name);
    if (first) {
      throw this.error(`duplicate connection name "${name}" (first defined at line ${first.pos.line})`, node.line);
    }
    const end = (tag: 'from' | 'to'): PortEndConfig => {
      const [e, again] = node.children.filter((c) => c.tag === tag);
      if (!e) throw this.error(`connection "${name}" has no <${tag}> element`, node.line);
      if (again) throw this.error(`connection "${name}" has a second <${tag}> element`, again.line);
      const where = `<${tag}> of connection "${name}"`;
      return { model: this.required(e, 'model', where), port: this.required(e, 'port', where), pos: this.pos(e.line) };
    };
    const from = end('from');
    const to = end('to');
    const variables = this.variables(node.children.filter((c) => c.tag === 'variable'), `connection "${name}"`);
    this.connections.push({ name, className, from, to, variables, pos: this.pos(node.line) });
  }

  private readPsEntry(node: XNode): void {
    const name = this.required(node, 'name', '<entry> in <providerSubscriberTable>');
    let provider: ProviderSubscriberConfig['provider'] | undefined;
    const subscribers: ProviderSubscriberConfig['subscribers'][number][] = [];
    for (const c of node.children) {
      if (c.tag !== 'provider' && c.tag !== 'subscriber') continue;
      const where = `<${c.tag}> of entry "${name}"`;
      const model = this.required(c, 'model', where);
      const ref = { model, variable: this.required(c, 'variable', where), pos: this.pos(c.line) };
      // OSK would pair these with the previous entry's provider: reject instead.
      if (c.tag === 'provider' && provider) throw this.error(`entry "${name}" has a second <provider>`, c.line);
      if (c.tag === 'subscriber' && !provider) {
        throw this.error(`entry "${name}": <subscriber> before its <provider>`, c.line);
      }
      if (c.tag === 'provider') provider = ref;
      else subscribers.push(ref);
    }
    if (!provider) throw this.error(`entry "${name}" has no <provider>`, node.line);
    this.providerSubscriber.push({ name, provider, subscribers, pos: this.pos(node.line) });
  }

  private readMesh(node: XNode): void {
    const name = this.required(node, 'name', `<${node.tag}> in <meshes>`);
    const level = this.required(node, 'level', `mesh "${name}"`);
    // OSK merges the items of same-named meshes into the last one; nobody means that.
    const first = this.meshes.find((m) => m.name === name);
    if (first) throw this.error(`duplicate mesh name "${name}" (first defined at line ${first.pos.line})`, node.line);
    // Other slots and empty ones are skipped, as OSK does.
    const items: MeshItemConfig[] = node.children
      .filter((c) => (c.tag === 'model' || c.tag === 'mesh') && c.text !== '')
      .map((c) => ({ kind: c.tag as MeshItemConfig['kind'], name: c.text, pos: this.pos(c.line) }));
    // OSK logs "Wrong level!" and treats the mesh as sub, which leaves e.g. level="TOP" un-iterated.
    if (level !== 'top' && level !== 'sub') throw this.error(`mesh "${name}": level="${level}" must be "top" or "sub"`, node.line);
    this.meshes.push({ name, level, items, pos: this.pos(node.line) });
  }

  private readLogOutput(node: XNode): void {
    if (this.logOutput) {
      throw this.error(`a second <${node.tag}> section (the first is at line ${this.logOutput.pos.line})`, node.line);
    }
    const number = (attr: string, parse: (s: string) => number, kind: string): number => {
      const raw = this.required(node, attr, `<${node.tag}>`);
      try {
        return parse(raw);
      } catch (e) {
        const message = `<${node.tag}> attribute ${attr}="${raw}" is not ${kind} (${(e as Error).message})`;
        throw this.error(message, node.line);
      }
    };
    const start = number('start', parseFiniteDouble, 'a number');
    const end = number('end', parseFiniteDouble, 'a number');
    const factor = number('factor', parseJavaInt, 'an integer');
    const delimiter = this.singleLine(node, 'delimiter', this.required(node, 'delimiter', `<${node.tag}>`));
    const entries = node.children
      .filter((c) => c.tag === 'entry')
      .map((c) => {
        const where = `<entry> in <${node.tag}>`;
        const format = this.singleLine(c, 'format', c.attrs['format']);
        const header = this.singleLine(c, 'header', c.attrs['header']);
        return {
          model: this.required(c, 'model', where),
          variable: this.required(c, 'variable', where),
          ...(format !== undefined && { format }),
          ...(header !== undefined && { header }),
          pos: this.pos(c.line),
        };
      });
    // Java Boolean.valueOf: "true" in any case, everything else is false.
    const alignHeader = node.attrs['alignHeader']?.toLowerCase() === 'true';
    this.logOutput = { start, end, factor, delimiter, alignHeader, entries, pos: this.pos(node.line) };
  }

  // ---- variables -------------------------------------------------------------------------

  /** Variable elements of any tag name; ones without text are skipped, as OSK gets no event for them. */
  private variables(nodes: readonly XNode[], owner: string): VariableConfig[] {
    return this.checkUnique(
      nodes.filter((n) => n.text !== '').map((n) => this.variable(n, owner)),
      owner,
    );
  }

  /** OSK silently keeps the last of two same-named variables; a second one is almost always a slip. */
  private checkUnique(vars: readonly VariableConfig[], owner: string): VariableConfig[] {
    const seen = new Map<string, VariableConfig>();
    for (const v of vars) {
      const first = seen.get(v.name);
      if (first) throw this.error(`${owner}: variable "${v.name}" is given twice (first at line ${first.pos.line})`, v.pos.line);
      seen.set(v.name, v);
    }
    return vars as VariableConfig[];
  }

  private variable(node: XNode, owner: string): VariableConfig {
    const name = this.required(node, 'name', `<${node.tag}> in ${owner}`);
    const pos = this.pos(node.line);
    const unit = node.attrs['unit'];
    const base = { name, pos, ...(unit !== undefined && { unit }) };
    const lengthAttr = node.attrs['length'];
    if (lengthAttr === undefined) return { ...base, value: node.text };
    const length = /^\+?\d+$/.test(lengthAttr) ? Number(lengthAttr) : NaN;
    // The bound keeps `same` from building a huge array; OSK's arrays have at most a few dozen elements.
    if (!(length <= MAX_ARRAY_LENGTH)) {
      throw this.error(
        `${owner}, variable "${name}": length="${lengthAttr}" is not an integer from 0 to ${MAX_ARRAY_LENGTH}`,
        node.line,
      );
    }
    const value = node.text.replace(/[\r\n]/g, '');
    // OSK splits on single spaces and fails on doubled or leading blanks; any blank run separates here.
    const given = value.trim() === '' ? [] : value.trim().split(/\s+/);
    // `same` counts when present, whatever its value (as in OSK): the text is repeated `length`
    // times, so it must hold one value (repeated by reference here, never joined into one string).
    const same = node.attrs['same'] !== undefined;
    const count = same ? given.length * length : given.length;
    if (count !== length) {
      const message = `${owner}, variable "${name}": length="${length}" but ${count} values are given${same ? ' (same="…" repeats one value)' : ''}`;
      throw this.error(message, node.line);
    }
    const values = same ? Array<string>(length).fill(given[0] ?? '') : given;
    return { ...base, value, length, values };
  }

  // ---- helpers ---------------------------------------------------------------------------

  /** A table's delimiter, header or format with a line break would break its rows. */
  private singleLine<T extends string | undefined>(node: XNode, attr: string, value: T): T {
    if (value !== undefined && /[\r\n\u2028\u2029]/.test(value)) {
      throw this.error(`<${node.tag}> attribute ${attr} contains a line break, which would break the table's rows`, node.line);
    }
    return value;
  }

  private required(node: XNode, attr: string, where: string): string {
    const v = node.attrs[attr];
    if (v === undefined) throw this.error(`${where} has no "${attr}" attribute`, node.line);
    return v;
  }

  private lineOf(index: number): number {
    let lo = 0;
    let hi = this.lineStarts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.lineStarts[mid]! <= index) lo = mid;
      else hi = mid - 1;
    }
    return lo + 1;
  }

  private pos(line: number): SourcePos {
    return { file: this.file, line };
  }

  private error(message: string, line: number): OskInputError {
    return new OskInputError(message, this.pos(line));
  }
}
