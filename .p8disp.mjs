// ../../../tmp/p8/disp.ts
import { readFileSync } from "node:fs";

// worker/kernel/xml-reader.ts
import { XMLParser, XMLValidator } from "fast-xml-parser";

// worker/kernel/errors.ts
var OskInputError = class extends Error {
  constructor(message, pos) {
    super(pos ? `${pos.file}:${pos.line}: ${message}` : message);
    this.pos = pos;
  }
  pos;
  name = "OskInputError";
};
var OskRunError = class extends Error {
  constructor(message, model, variable) {
    super(message);
    this.model = model;
    this.variable = variable;
  }
  model;
  variable;
  name = "OskRunError";
};

// worker/kernel/java-parse.ts
function numberFormatError(text) {
  return new Error(`For input string: "${text}"`);
}
function javaTrim(text) {
  let start = 0;
  let end = text.length;
  while (start < end && text.charCodeAt(start) <= 32) start++;
  while (end > start && text.charCodeAt(end - 1) <= 32) end--;
  return text.slice(start, end);
}
var JAVA_DECIMAL = /^[+-]?(?:NaN|Infinity|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[fFdD]?)$/;
function parseJavaDouble(text) {
  const t = javaTrim(text);
  if (t === "") throw new Error("empty String");
  if (!JAVA_DECIMAL.test(t)) throw numberFormatError(t);
  if (t.endsWith("NaN")) return NaN;
  if (t.endsWith("Infinity")) return t.startsWith("-") ? -Infinity : Infinity;
  return Number(/[fFdD]$/.test(t) ? t.slice(0, -1) : t);
}
var JAVA_INTEGER = /^[+-]?\d+$/;
function parseJavaIntegral(text, min, max) {
  if (!JAVA_INTEGER.test(text)) throw numberFormatError(text);
  const value = BigInt(text);
  if (value < min || value > max) throw numberFormatError(text);
  return Number(value);
}
function parseJavaInt(text) {
  return parseJavaIntegral(text, -(2n ** 31n), 2n ** 31n - 1n);
}
function parseJavaLong(text) {
  return parseJavaIntegral(text, -(2n ** 63n), 2n ** 63n - 1n);
}
function parseJavaBoolean(text) {
  const lower = text.toLowerCase();
  if (lower === "true") return true;
  if (lower === "false") return false;
  throw new Error(
    `The argument "${text}" for the boolean field is illegal! The only legal values are "true" and "false".`
  );
}

// worker/kernel/time-handler.ts
var TIME_HANDLER_VARIABLES = {
  simulatedMissionTimeString: { type: "String", access: "manipulatable" },
  interval: { type: "long", access: "manipulatable", unit: "ms" },
  stepSize: { type: "long", access: "manipulatable", unit: "ms" },
  simulatedMissionTime: { type: "long", access: "readable", unit: "ms" },
  systemTime: { type: "long", access: "readable", unit: "ms" },
  integrationSteps: { type: "long", access: "readable" }
};
var TIME_HANDLER_CLASS = "org.opensimkit.TimeHandler";
var TimeHandler = class {
  name = "timeHandler";
  simulatedMissionTimeString = "010-03-01T22:55:00.000+0000";
  interval = 0;
  stepSize = 0;
  /** Readables: OSK keeps them 0 until the first update(); the first table row shows 1970. */
  simulatedMissionTime = 0;
  systemTime = 0;
  integrationSteps = 0;
  simTimeMs = 0;
  sysTimeMs = 0;
  ticks = 0;
  /** Parses the mission start time (`yyyy-MM-ddTHH:mm:ss.SSS+HHMM`); throws on a bad string. */
  init() {
    this.sysTimeMs = 0;
    this.ticks = 0;
    this.simTimeMs = parseMissionTime(this.simulatedMissionTimeString);
  }
  /** Start-of-step mission time in ms; models that ask the clock directly see this value. */
  getSimulatedMissionTime() {
    return this.simTimeMs;
  }
  getSimulatedMissionTimeAsDouble() {
    return this.simTimeMs / 1e3;
  }
  getStepSizeAsDouble() {
    return this.stepSize / 1e3;
  }
  getSimulatorTicks() {
    return this.ticks;
  }
  /** `yyyy, MM, dd, HH, mm, ss` in UTC, the format Celestia's Lua hook reads. */
  getCelestiaUTCJulian2000() {
    const d = new Date(this.simTimeMs);
    const p = (n) => String(n).padStart(2, "0");
    return `${String(d.getUTCFullYear()).padStart(4, "0")}, ${p(d.getUTCMonth() + 1)}, ${p(d.getUTCDate())}, ${p(d.getUTCHours())}, ${p(d.getUTCMinutes())}, ${p(d.getUTCSeconds())}`;
  }
  /** The readables show the start time before the first step (OSK 3.7 leaves them at 0, i.e. 1970). */
  publishStartTime() {
    this.simulatedMissionTime = this.simTimeMs;
  }
  update() {
    this.ticks++;
    this.simTimeMs += this.stepSize;
    this.sysTimeMs += this.interval;
    this.integrationSteps = this.ticks;
    this.simulatedMissionTime = this.simTimeMs;
    this.systemTime = this.sysTimeMs;
  }
};
var MISSION_TIME = /^\s*(\d{1,4})-(\d{1,2})-(\d{1,2})T(\d{1,2}):(\d{1,2}):(\d{1,2})\.(\d{1,3})\s*(?:([+-])(\d{2}):?(\d{2})|Z)?\s*$/;
function parseMissionTime(text) {
  const m = MISSION_TIME.exec(text);
  if (!m) {
    throw new Error(`Unparseable mission time "${text}" (expected yyyy-MM-ddTHH:mm:ss.SSS+0000)`);
  }
  const n = (i) => Number(m[i]);
  let ms = Date.UTC(0, n(2) - 1, n(3), n(4), n(5), n(6), n(7));
  const d = new Date(ms);
  d.setUTCFullYear(n(1) + d.getUTCFullYear() - 1900);
  ms = d.getTime();
  if (m[8]) {
    const offsetMin = (n(9) * 60 + n(10)) * (m[8] === "-" ? -1 : 1);
    ms -= offsetMin * 6e4;
  }
  return ms;
}

// worker/kernel/values.ts
function own(record, key) {
  return Object.hasOwn(record, key) ? record[key] : void 0;
}
function parseScalar(type, text) {
  switch (type) {
    case "double":
    case "double[]": {
      const v = parseJavaDouble(text);
      if (!Number.isFinite(v)) {
        const why = /n/i.test(text) ? "is not a finite number" : "is beyond the range of a double (\xB11.8E308)";
        throw new Error(`"${text.trim()}" ${why}`);
      }
      return v;
    }
    case "int":
    case "int[]":
      return parseJavaInt(text);
    case "long":
      return parseJavaLong(text);
    case "boolean":
      return parseJavaBoolean(text);
    case "String":
      return text;
  }
}
function isArrayType(type) {
  return type === "double[]" || type === "int[]";
}
var LIMITS = /* @__PURE__ */ new Map([
  [TIME_HANDLER_VARIABLES["stepSize"], (v) => v > 0 ? void 0 : "must be > 0 ms"],
  [TIME_HANDLER_VARIABLES["interval"], (v) => v >= 0 ? void 0 : "must be \u2265 0 ms"]
]);
function parseValue(spec, text) {
  const value = parseScalar(spec.type, text);
  const why = typeof value === "number" ? LIMITS.get(spec)?.(value) : void 0;
  if (why !== void 0) throw new Error(`${text.trim()} ${why}`);
  return value;
}
function setScalar(target, field, spec, text) {
  target[field] = parseValue(spec, text);
}
function setArray(target, field, spec, texts) {
  const arr = target[field];
  if (texts.length !== arr.length) {
    throw new Error(`array "${field}" has length ${arr.length}, but ${texts.length} values were given`);
  }
  const parsed = texts.map((t) => parseScalar(spec.type, t));
  for (let i = 0; i < parsed.length; i++) arr[i] = parsed[i];
}

// worker/kernel/xml-reader.ts
var parseFiniteDouble = (text) => parseScalar("double", text);
var MAX_ARRAY_LENGTH = 1e5;
var PREDEFINED_ENTITIES = /* @__PURE__ */ new Map([
  ["lt", "<"],
  ["gt", ">"],
  ["amp", "&"],
  ["quot", '"'],
  ["apos", "'"]
]);
var PARSER = new XMLParser({
  preserveOrder: true,
  captureMetaData: true,
  ignoreAttributes: false,
  attributeNamePrefix: "",
  parseTagValue: false,
  parseAttributeValue: false,
  trimValues: false,
  processEntities: false,
  htmlEntities: false,
  cdataPropName: "#cdata"
});
var META = XMLParser.getMetaDataSymbol();
var keyOf = (raw) => Object.keys(raw).find((k) => k !== ":@");
var isElementKey = (key) => !key.startsWith("#") && !key.startsWith("?");
function readOskXml(text, file2) {
  return new OskXmlReader(text.charCodeAt(0) === 65279 ? text.slice(1) : text, file2).read();
}
var FORBIDDEN_CHAR = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\uFFFE\uFFFF]|[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/;
function describeChar(c) {
  const code = c.charCodeAt(0);
  const hex = `U+${code.toString(16).toUpperCase().padStart(4, "0")}`;
  if (code === 0) return `${hex} (NUL)`;
  if (code === 27) return `${hex} (ESC)`;
  if (code < 32) return `${hex} (a control character)`;
  if (code >= 55296 && code <= 57343) return `${hex} (a lone surrogate)`;
  return `${hex} (a non-character)`;
}
var OskXmlReader = class {
  constructor(text, file2) {
    this.text = text;
    this.file = file2;
    for (let i = text.indexOf("\n"); i >= 0; i = text.indexOf("\n", i + 1)) this.lineStarts.push(i + 1);
  }
  text;
  file;
  lineStarts = [0];
  templates = /* @__PURE__ */ new Map();
  kernel = [];
  timeHandler = [];
  systemLine;
  models = [];
  connections = [];
  providerSubscriber = [];
  meshes = [];
  logOutput;
  read() {
    const root = this.parse();
    for (const section of root.children) this.readSection(section);
    return {
      file: this.file,
      system: { kernel: this.kernel, timeHandler: this.timeHandler, pos: this.pos(this.systemLine ?? root.line) },
      models: this.models,
      connections: this.connections,
      providerSubscriber: this.providerSubscriber,
      meshes: this.meshes,
      ...this.logOutput && { logOutput: this.logOutput }
    };
  }
  // ---- XML level -------------------------------------------------------------------------
  parse() {
    if (this.text.trim() === "") throw new OskInputError(`${this.file}: the input file is empty`);
    const forbidden = FORBIDDEN_CHAR.exec(this.text);
    if (forbidden) {
      const hint = this.text.indexOf("\0") >= 0 && /<\u0000|\u0000</.test(this.text) ? "; the file looks UTF-16 encoded without a byte-order mark: save it as UTF-8" : "";
      throw this.error(`character ${describeChar(forbidden[0])} is not allowed in an XML file${hint}`, this.lineOf(forbidden.index));
    }
    const decl = /<!(DOCTYPE|ENTITY)/i.exec(this.text);
    if (decl) {
      const message = `DOCTYPE and ENTITY declarations are not allowed in OSK input (found <!${decl[1]})`;
      throw this.error(message, this.lineOf(decl.index));
    }
    const valid = XMLValidator.validate(this.text);
    if (valid !== true) {
      const open = /^Invalid '(\[.*\])' found\.$/.exec(valid.err.msg);
      if (open) {
        const tags = JSON.parse(open[1]).map((t) => `<${t}>`).join(", ");
        throw this.error(`not well-formed XML: the file ends inside unclosed elements ${tags}`, this.lineStarts.length);
      }
      throw this.error(`not well-formed XML: ${valid.err.msg}`, valid.err.line);
    }
    let top;
    try {
      top = PARSER.parse(this.text);
    } catch (e) {
      throw new OskInputError(`${this.file}: cannot read the XML: ${e instanceof Error ? e.message : String(e)}`);
    }
    const elements = top.filter((n) => isElementKey(keyOf(n)));
    if (!elements[0]) throw new OskInputError(`${this.file}: no root element`);
    const root = this.toNode(elements[0], 1);
    if (elements[1]) {
      const extra = this.toNode(elements[1], 1);
      throw this.error(`a second root element <${extra.tag}> (the root is <${root.tag}>)`, extra.line);
    }
    const rootEnd = this.metaOf(elements[0]).endIndex ?? this.text.length;
    const tail = this.text.slice(rootEnd).replace(/<!--[\s\S]*?-->|<\?[\s\S]*?\?>/g, (m) => m.replace(/[^\n]/g, " "));
    const junk = tail.search(/\S/);
    if (junk >= 0) throw this.error("text after the root element", this.lineOf(rootEnd + junk));
    return root;
  }
  /** Converts one fast-xml-parser preserveOrder node; `line` is used when it has no metadata. */
  toNode(raw, line) {
    const tag = keyOf(raw);
    const { startIndex } = this.metaOf(raw);
    const nodeLine = startIndex === void 0 ? line : this.lineOf(startIndex);
    const attrs = /* @__PURE__ */ Object.create(null);
    for (const [k, v] of Object.entries(raw[":@"] ?? {})) {
      attrs[k] = this.decodeEntities(v, nodeLine);
    }
    const children = [];
    let text = "";
    for (const item of raw[tag]) {
      const key = keyOf(item);
      let piece;
      if (key === "#text") piece = this.decodeEntities(item[key], nodeLine);
      else if (key === "#cdata") piece = item[key][0]?.["#text"] ?? "";
      else if (isElementKey(key)) children.push(this.toNode(item, nodeLine));
      if (piece !== void 0 && piece.trim() !== "") text += piece;
    }
    return { tag, attrs, children, text, line: nodeLine };
  }
  metaOf(raw) {
    return raw[META] ?? {};
  }
  decodeEntities(s, line) {
    return s.replace(/&([^;&\s]*);?/g, (ref, body) => {
      const named = PREDEFINED_ENTITIES.get(body);
      const code = /^#x[0-9a-f]+$/i.test(body) ? parseInt(body.slice(2), 16) : /^#[0-9]+$/.test(body) ? parseInt(body.slice(1), 10) : void 0;
      if (ref.endsWith(";") && named !== void 0) return named;
      if (ref.endsWith(";") && code !== void 0 && code > 0 && code <= 1114111) {
        const c = String.fromCodePoint(code);
        if (FORBIDDEN_CHAR.test(c)) throw this.error(`character reference "${ref}" stands for ${describeChar(c)}, which is not allowed in an XML file`, line);
        return c;
      }
      const known = "&lt; &gt; &amp; &quot; &apos; and &#N;";
      throw this.error(`invalid or undefined entity reference "${ref}" (only ${known} exist)`, line);
    });
  }
  /**
   * Applies `template="T"` attributes. OSK re-fires a template's stored events just before the
   * element's own start event, so a variable template on <model template="T"> lands on the model
   * before it. That is a defect; here the template's content is inserted as the first children
   * (and text) of the element that names it, which is what such a file means.
   */
  expandTemplates(node) {
    const ref = node.attrs["template"];
    const own2 = node.children.map((c) => this.expandTemplates(c));
    const changed = own2.some((c, i) => c !== node.children[i]);
    if (ref === void 0) return changed ? { ...node, children: own2 } : node;
    const t = this.templates.get(ref);
    if (!t) {
      const hint = "a template must be defined in <templates> before it is used";
      throw this.error(`unknown template "${ref}" (${hint})`, node.line);
    }
    const ownNames = new Set(own2.map((c) => c.attrs["name"]).filter((n) => n !== void 0));
    const inherited = t.children.filter((c) => c.attrs["name"] === void 0 || !ownNames.has(c.attrs["name"]));
    return { ...node, children: [...inherited, ...own2], text: t.text + node.text };
  }
  // ---- sections ------------------------------------------------------------------------
  readSection(raw) {
    const kind = raw.tag.toLowerCase();
    if (kind === "templates") return this.readTemplates(raw);
    const section = this.expandTemplates(raw);
    switch (kind) {
      case "system":
        return this.readSystem(section);
      case "models":
        return section.children.forEach((m) => this.readModel(m));
      case "connections":
        return section.children.forEach((c) => this.readConnection(c));
      case "providersubscribertable":
        return section.children.filter((e) => e.tag === "entry").forEach((e) => this.readPsEntry(e));
      case "meshes":
        return section.children.forEach((m) => this.readMesh(m));
      case "logoutput":
        return this.readLogOutput(section);
      default:
        return;
    }
  }
  /** Every child of <templates> is a template; templates may use templates defined before them. */
  readTemplates(section) {
    for (const raw of section.children) {
      const name = this.required(raw, "name", `<${raw.tag}> in <templates>`);
      const prior = this.templates.get(name);
      if (prior) throw this.error(`a template with the name "${name}" already exists (line ${prior.line})`, raw.line);
      const t = this.expandTemplates(raw);
      this.templates.set(name, { children: t.children, text: t.text, line: raw.line });
    }
  }
  readSystem(section) {
    this.systemLine ??= section.line;
    for (const group of section.children) {
      const target = group.tag === "timeHandler" ? this.timeHandler : group.tag === "systemDescription" || group.tag === "simulationControl" ? this.kernel : void 0;
      if (!target) continue;
      target.push(...this.variables(group.children, `system/${group.tag}`));
      this.checkUnique(target, target === this.kernel ? "SimKernel" : "timeHandler");
    }
  }
  readModel(node) {
    const name = this.required(node, "name", `<${node.tag}> in <models>`);
    const className = this.required(node, "class", `model "${name}"`);
    const first = this.models.find((m) => m.name === name);
    if (first) throw this.error(`duplicate model name "${name}" (first defined at line ${first.pos.line})`, node.line);
    const variables = this.variables(node.children, `model "${name}"`);
    this.models.push({ name, className, variables, pos: this.pos(node.line) });
  }
  readConnection(node) {
    const name = this.required(node, "name", `<${node.tag}> in <connections>`);
    const className = this.required(node, "class", `connection "${name}"`);
    const first = this.connections.find((c) => c.name === name);
    if (first) {
      throw this.error(`duplicate connection name "${name}" (first defined at line ${first.pos.line})`, node.line);
    }
    const end = (tag) => {
      const [e, again] = node.children.filter((c) => c.tag === tag);
      if (!e) throw this.error(`connection "${name}" has no <${tag}> element`, node.line);
      if (again) throw this.error(`connection "${name}" has a second <${tag}> element`, again.line);
      const where = `<${tag}> of connection "${name}"`;
      return { model: this.required(e, "model", where), port: this.required(e, "port", where), pos: this.pos(e.line) };
    };
    const from = end("from");
    const to = end("to");
    const variables = this.variables(node.children.filter((c) => c.tag === "variable"), `connection "${name}"`);
    this.connections.push({ name, className, from, to, variables, pos: this.pos(node.line) });
  }
  readPsEntry(node) {
    const name = this.required(node, "name", "<entry> in <providerSubscriberTable>");
    let provider;
    const subscribers = [];
    for (const c of node.children) {
      if (c.tag !== "provider" && c.tag !== "subscriber") continue;
      const where = `<${c.tag}> of entry "${name}"`;
      const model = this.required(c, "model", where);
      const ref = { model, variable: this.required(c, "variable", where), pos: this.pos(c.line) };
      if (c.tag === "provider" && provider) throw this.error(`entry "${name}" has a second <provider>`, c.line);
      if (c.tag === "subscriber" && !provider) {
        throw this.error(`entry "${name}": <subscriber> before its <provider>`, c.line);
      }
      if (c.tag === "provider") provider = ref;
      else subscribers.push(ref);
    }
    if (!provider) throw this.error(`entry "${name}" has no <provider>`, node.line);
    this.providerSubscriber.push({ name, provider, subscribers, pos: this.pos(node.line) });
  }
  readMesh(node) {
    const name = this.required(node, "name", `<${node.tag}> in <meshes>`);
    const level = this.required(node, "level", `mesh "${name}"`);
    const first = this.meshes.find((m) => m.name === name);
    if (first) throw this.error(`duplicate mesh name "${name}" (first defined at line ${first.pos.line})`, node.line);
    const items = node.children.filter((c) => (c.tag === "model" || c.tag === "mesh") && c.text !== "").map((c) => ({ kind: c.tag, name: c.text, pos: this.pos(c.line) }));
    if (level !== "top" && level !== "sub") throw this.error(`mesh "${name}": level="${level}" must be "top" or "sub"`, node.line);
    this.meshes.push({ name, level, items, pos: this.pos(node.line) });
  }
  readLogOutput(node) {
    if (this.logOutput) {
      throw this.error(`a second <${node.tag}> section (the first is at line ${this.logOutput.pos.line})`, node.line);
    }
    const number = (attr, parse2, kind) => {
      const raw = this.required(node, attr, `<${node.tag}>`);
      try {
        return parse2(raw);
      } catch (e) {
        const message = `<${node.tag}> attribute ${attr}="${raw}" is not ${kind} (${e.message})`;
        throw this.error(message, node.line);
      }
    };
    const start = number("start", parseFiniteDouble, "a number");
    const end = number("end", parseFiniteDouble, "a number");
    const factor = number("factor", parseJavaInt, "an integer");
    const delimiter = this.singleLine(node, "delimiter", this.required(node, "delimiter", `<${node.tag}>`));
    const entries = node.children.filter((c) => c.tag === "entry").map((c) => {
      const where = `<entry> in <${node.tag}>`;
      const format = this.singleLine(c, "format", c.attrs["format"]);
      const header = this.singleLine(c, "header", c.attrs["header"]);
      return {
        model: this.required(c, "model", where),
        variable: this.required(c, "variable", where),
        ...format !== void 0 && { format },
        ...header !== void 0 && { header },
        pos: this.pos(c.line)
      };
    });
    const alignHeader = node.attrs["alignHeader"]?.toLowerCase() === "true";
    this.logOutput = { start, end, factor, delimiter, alignHeader, entries, pos: this.pos(node.line) };
  }
  // ---- variables -------------------------------------------------------------------------
  /** Variable elements of any tag name; ones without text are skipped, as OSK gets no event for them. */
  variables(nodes, owner) {
    return this.checkUnique(
      nodes.filter((n) => n.text !== "").map((n) => this.variable(n, owner)),
      owner
    );
  }
  /** OSK silently keeps the last of two same-named variables; a second one is almost always a slip. */
  checkUnique(vars, owner) {
    const seen = /* @__PURE__ */ new Map();
    for (const v of vars) {
      const first = seen.get(v.name);
      if (first) throw this.error(`${owner}: variable "${v.name}" is given twice (first at line ${first.pos.line})`, v.pos.line);
      seen.set(v.name, v);
    }
    return vars;
  }
  variable(node, owner) {
    const name = this.required(node, "name", `<${node.tag}> in ${owner}`);
    const pos = this.pos(node.line);
    const unit = node.attrs["unit"];
    const base = { name, pos, ...unit !== void 0 && { unit } };
    const lengthAttr = node.attrs["length"];
    if (lengthAttr === void 0) return { ...base, value: node.text };
    const length = /^\+?\d+$/.test(lengthAttr) ? Number(lengthAttr) : NaN;
    if (!(length <= MAX_ARRAY_LENGTH)) {
      throw this.error(
        `${owner}, variable "${name}": length="${lengthAttr}" is not an integer from 0 to ${MAX_ARRAY_LENGTH}`,
        node.line
      );
    }
    const value = node.text.replace(/[\r\n]/g, "");
    const given = value.trim() === "" ? [] : value.trim().split(/\s+/);
    const same = node.attrs["same"] !== void 0;
    const count = same ? given.length * length : given.length;
    if (count !== length) {
      const message = `${owner}, variable "${name}": length="${length}" but ${count} values are given${same ? ' (same="\u2026" repeats one value)' : ""}`;
      throw this.error(message, node.line);
    }
    const values = same ? Array(length).fill(given[0] ?? "") : given;
    return { ...base, value, length, values };
  }
  // ---- helpers ---------------------------------------------------------------------------
  /** A table's delimiter, header or format with a line break would break its rows. */
  singleLine(node, attr, value) {
    if (value !== void 0 && /[\r\n\u2028\u2029]/.test(value)) {
      throw this.error(`<${node.tag}> attribute ${attr} contains a line break, which would break the table's rows`, node.line);
    }
    return value;
  }
  required(node, attr, where) {
    const v = node.attrs[attr];
    if (v === void 0) throw this.error(`${where} has no "${attr}" attribute`, node.line);
    return v;
  }
  lineOf(index) {
    let lo = 0;
    let hi = this.lineStarts.length - 1;
    while (lo < hi) {
      const mid = lo + hi + 1 >> 1;
      if (this.lineStarts[mid] <= index) lo = mid;
      else hi = mid - 1;
    }
    return lo + 1;
  }
  pos(line) {
    return { file: this.file, line };
  }
  error(message, line) {
    return new OskInputError(message, this.pos(line));
  }
};

// worker/kernel/model.ts
var STEP_OK = 0;
var STEP_AGAIN = -1;
var STEP_ERROR = 1;
var NO_BOUNDARY = -999999.99;
var BASE_VARIABLES = {
  description: { type: "String", access: "manipulatable", description: "Free text from the input file" },
  type: { type: "String", access: "manipulatable", description: "Model type name" },
  name: { type: "String", access: "readable", description: "Instance name from the input file" },
  numSolverType: { type: "String", access: "readable", description: "Numerical solver of the model" },
  maxIntegStepSize: { type: "double", access: "readable", unit: "s", description: "Largest integration step" },
  minIntegStepSize: { type: "double", access: "readable", unit: "s", description: "Smallest integration step" },
  rStep: { type: "int", access: "readable", description: "1 if the model joins the regulation-step list" },
  tStep: { type: "int", access: "readable", description: "1 if the model joins the time-step list" }
};
var Model = class {
  description = null;
  type;
  name;
  numSolverType;
  maxIntegStepSize;
  minIntegStepSize;
  rStep;
  tStep;
  ctx;
  constructor(name, ctx) {
    const d = this.constructor.descriptor;
    this.name = name;
    this.ctx = ctx;
    this.type = d.type;
    this.numSolverType = d.solver;
    this.maxIntegStepSize = d.maxIntegStepSize;
    this.minIntegStepSize = d.minIntegStepSize;
    this.rStep = d.regulStep ? 1 : 0;
    this.tStep = d.timeStep ? 1 : 0;
  }
  /** Runs once after the model's XML variables are set (and again on `call <model> init`). */
  init() {
  }
  /** Runs once when the run starts, before the initial boundary iteration: all models are built and initialised. */
  start() {
  }
  timeStep(_time, _dt) {
    return STEP_OK;
  }
  regulStep() {
    return STEP_OK;
  }
  iterationStep() {
    return STEP_OK;
  }
  backIterStep() {
    return STEP_OK;
  }
};
function allVariables(d) {
  return { ...BASE_VARIABLES, ...d.variables };
}
function defineModel(def, base) {
  const descriptor = {
    className: def.className,
    type: def.type ?? def.className.slice(def.className.lastIndexOf(".") + 1),
    solver: def.solver.name,
    maxIntegStepSize: def.solver.maxStep,
    minIntegStepSize: def.solver.minStep,
    timeStep: def.lists.includes("timeStep"),
    regulStep: def.lists.includes("regulStep"),
    summary: def.summary,
    ports: def.ports,
    variables: def.variables,
    ...def.callables ? { callables: def.callables } : {}
  };
  const variables = Object.entries(def.variables);
  const ports = Object.keys(def.ports);
  const Base = base ?? Model;
  class Defined extends Base {
    static descriptor = descriptor;
    constructor(name, ctx) {
      super(name, ctx);
      const fields = this;
      for (const [field, spec] of variables) fields[field] = initialValue(spec);
      for (const field of ports) fields[field] = void 0;
    }
  }
  return Defined;
}
function initialValue(spec) {
  const v = spec.initial;
  if (spec.type === "double[]" || spec.type === "int[]") {
    return Array.isArray(v) ? [...v] : new Array(spec.length ?? 0).fill(typeof v === "number" ? v : 0);
  }
  if (v !== void 0) return v;
  if (spec.type === "String") return null;
  return spec.type === "boolean" ? false : 0;
}
function declare(type, access, unit, description, extra) {
  return { type, access, ...unit ? { unit } : {}, description, ...extra };
}
function builders(access) {
  return {
    /** A double; unit '' for dimensionless. */
    double: (unit, description, opts = {}) => declare("double", access, unit, description, opts),
    int: (description, initial) => declare("int", access, "", description, initial === void 0 ? {} : { initial }),
    string: (description) => declare("String", access, "", description, {}),
    /** A double[] of fixed length (zeros unless `initial` is given). */
    array: (length, unit, description, initial) => declare("double[]", access, unit, description, initial ? { length, initial } : { length })
  };
}
var manipulatable = builders("manipulatable");
var readable = builders("readable");

// worker/kernel/ports.ts
var PORT_CLASS_NAMES = {
  "org.opensimkit.ports.PureGasPort": "PureGasPort",
  "org.opensimkit.ports.PureLiquidPort": "PureLiquidPort",
  "org.opensimkit.ports.AnalogPort": "AnalogPort"
};
var PORT_JAVA_CLASS = {
  PureGasPort: "org.opensimkit.ports.PureGasPort",
  PureLiquidPort: "org.opensimkit.ports.PureLiquidPort",
  AnalogPort: "org.opensimkit.ports.AnalogPort"
};
var FluidPort = class {
  constructor(name, portType) {
    this.name = name;
    this.portType = portType;
  }
  name;
  portType;
  fluid = null;
  pressure = 0;
  temperature = 0;
  massflow = 0;
  boundaryFluid = null;
  boundaryPressure = 0;
  boundaryTemperature = 0;
  boundaryMassflow = 0;
  /** Downstream value set, written by the upstream model in the forward pass. */
  setOutput(fluid, pressure, temperature, massflow) {
    this.fluid = fluid;
    this.pressure = pressure;
    this.temperature = temperature;
    this.massflow = massflow;
  }
  /** Boundary demand, written by the downstream model in the backward pass. */
  setBoundary(fluid, pressure, temperature, massflow) {
    this.boundaryFluid = fluid;
    this.boundaryPressure = pressure;
    this.boundaryTemperature = temperature;
    this.boundaryMassflow = massflow;
  }
};
var AnalogPort = class {
  constructor(name) {
    this.name = name;
  }
  name;
  analogValue = 0;
  portType = "AnalogPort";
};
function createPort(type, name) {
  return type === "AnalogPort" ? new AnalogPort(name) : new FluidPort(name, type);
}
var FLUID_PORT_VARIABLES = {
  fluid: { type: "String", access: "manipulatable", description: "Fluid flowing downstream" },
  pressure: { type: "double", access: "manipulatable", unit: "Pa", description: "Pressure written by the upstream model" },
  temperature: { type: "double", access: "manipulatable", unit: "K", description: "Temperature written by the upstream model" },
  massflow: { type: "double", access: "manipulatable", unit: "kg/s", description: "Mass flow written by the upstream model" },
  boundaryFluid: { type: "String", access: "manipulatable", description: "Fluid the downstream model asks for" },
  boundaryPressure: { type: "double", access: "manipulatable", unit: "Pa", description: "Pressure demand of the downstream model (negative: none)" },
  boundaryTemperature: { type: "double", access: "manipulatable", unit: "K", description: "Temperature demand of the downstream model (negative: none)" },
  boundaryMassflow: { type: "double", access: "manipulatable", unit: "kg/s", description: "Mass flow demand of the downstream model" }
};
var ANALOG_PORT_VARIABLES = {
  analogValue: { type: "double", access: "manipulatable", description: "Signal value (e.g. a valve command)" }
};
function portVariables(type) {
  return type === "AnalogPort" ? ANALOG_PORT_VARIABLES : FLUID_PORT_VARIABLES;
}

// worker/kernel/mesh.ts
var MAX_MESH_PASSES = 20;
var Mesh = class _Mesh {
  constructor(name, level, log) {
    this.name = name;
    this.level = level;
    this.log = log;
  }
  name;
  level;
  log;
  /** Passes used by the last iterationStep() (for diagnostics and tests). */
  lastPasses = 0;
  items = [];
  /** The item being called; left set only when a call threw, so the failing model can be named. */
  active = null;
  /** 0 = converged (or gave up after MAX_MESH_PASSES, as OSK does), 1 = a model failed. */
  iterationStep() {
    const items = this.items;
    for (let pass = 0; pass < MAX_MESH_PASSES; pass++) {
      this.lastPasses = pass + 1;
      for (let i = items.length - 1; i >= 0; i--) {
        const item = items[i];
        this.active = item;
        const r = item instanceof _Mesh ? item.iterationStep() : item.backIterStep();
        if (r === 1) {
          this.log.error(`Mesh '${this.name}': backiteration step error in '${item.name}'.`, this.name);
          return this.done(1);
        }
      }
      let converged = true;
      for (const item of items) {
        if (item instanceof _Mesh) continue;
        this.active = item;
        const r = item.iterationStep();
        if (r === 1) {
          this.log.error(`Mesh '${this.name}': iteration step error in '${item.name}'.`, this.name);
          return this.done(1);
        }
        if (r === STEP_AGAIN) converged = false;
      }
      if (converged) return this.done(STEP_OK);
    }
    this.log.error(`Maximum number of iterations of mesh '${this.name}' exceeded!`, this.name);
    return this.done(STEP_OK);
  }
  done(code) {
    this.active = null;
    return code;
  }
};
function linkMeshes(configs, modelNamed, log) {
  const byName = new Map(configs.map((mc) => [mc.name, mc]));
  for (const mc of configs) {
    for (const it of mc.items) {
      const found = it.kind === "mesh" ? byName.has(it.name) : modelNamed(it.name) !== void 0;
      if (!found) throw new OskInputError(`mesh "${mc.name}": unknown ${it.kind} "${it.name}"`, it.pos);
    }
  }
  checkNoCycle(configs, byName);
  const parent = /* @__PURE__ */ new Map();
  for (const mc of configs) {
    for (const it of mc.items) {
      const key = `${it.kind}:${it.name}`;
      const first = parent.get(key);
      if (first) {
        const where = first.mesh === mc ? `twice in mesh "${mc.name}"` : `in meshes "${first.mesh.name}" and "${mc.name}"`;
        throw new OskInputError(`${it.kind} "${it.name}" is ${where} (line ${first.item.pos.line}); each may be iterated in one place only`, it.pos);
      }
      parent.set(key, { mesh: mc, item: it });
    }
  }
  checkNesting(configs, parent);
  const tops = configs.filter((mc) => mc.level === "top");
  if (configs.length > 0 && tops.length === 0) {
    const names = configs.map((mc) => `"${mc.name}"`).join(", ");
    throw new OskInputError(`no mesh has level="top" (meshes ${names}); nothing would be iterated`, configs[0].pos);
  }
  for (const mc of configs) {
    const holder = parent.get(`mesh:${mc.name}`);
    if (mc.level === "top" && holder) {
      throw new OskInputError(`mesh "${mc.name}" has level="top" but is inside mesh "${holder.mesh.name}"; make it level="sub"`, holder.item.pos);
    }
    if (mc.level === "sub" && !holder) {
      throw new OskInputError(`mesh "${mc.name}" has level="sub" but no mesh contains it, so it would never be iterated`, mc.pos);
    }
  }
  const meshes = /* @__PURE__ */ new Map();
  for (const mc of configs) meshes.set(mc.name, new Mesh(mc.name, mc.level, log));
  for (const mc of configs) {
    meshes.get(mc.name).items = mc.items.map((it) => it.kind === "mesh" ? meshes.get(it.name) : modelNamed(it.name));
  }
  return tops.map((mc) => meshes.get(mc.name));
}
var MAX_MESH_DEPTH = 64;
function checkNoCycle(configs, byName) {
  const state = /* @__PURE__ */ new Map();
  for (const root of configs) {
    if (state.has(root.name)) continue;
    const stack = [{ mesh: root, next: 0 }];
    state.set(root.name, "open");
    while (stack.length > 0) {
      const frame = stack[stack.length - 1];
      const it = frame.mesh.items[frame.next++];
      if (!it) {
        state.set(frame.mesh.name, "done");
        stack.pop();
      } else if (it.kind === "mesh" && state.get(it.name) === "open") {
        const cycle = [...stack.slice(stack.findIndex((f) => f.mesh.name === it.name)).map((f) => f.mesh.name), it.name];
        const shown = cycle.map((n) => `"${n}"`);
        if (shown.length > 8) shown.splice(4, shown.length - 6, `\u2026 ${shown.length - 6} more \u2026`);
        const what = cycle.length === 2 ? `mesh "${it.name}" contains itself` : `meshes contain each other (${shown.join(" contains ")})`;
        throw new OskInputError(`${what}: the iteration would never end`, it.pos);
      } else if (it.kind === "mesh" && !state.has(it.name)) {
        state.set(it.name, "open");
        stack.push({ mesh: byName.get(it.name), next: 0 });
      }
    }
  }
}
function checkNesting(configs, holders) {
  for (const mc of configs) {
    let depth = 1;
    for (let up = holders.get(`mesh:${mc.name}`); up; up = holders.get(`mesh:${up.mesh.name}`)) {
      if (++depth > MAX_MESH_DEPTH) throw new OskInputError(`mesh "${mc.name}" is nested more than ${MAX_MESH_DEPTH} meshes deep`, mc.pos);
    }
  }
}

// worker/kernel/provider-subscriber.ts
var ProviderSubscriberTable = class {
  constructor(links) {
    this.links = links;
  }
  links;
  calc() {
    for (const l of this.links) l.subscriber[l.subscriberField] = l.provider[l.providerField];
  }
};

// worker/kernel/java-format.ts
var BOXED = {
  double: "java.lang.Double",
  int: "java.lang.Integer",
  long: "java.lang.Long",
  boolean: "java.lang.Boolean",
  String: "java.lang.String"
};
var JavaFormatError = class extends Error {
  constructor(javaException, detail, format) {
    super(`format "${format}": ${javaException}: ${detail}`);
    this.javaException = javaException;
    this.format = format;
  }
  javaException;
  format;
  name = "JavaFormatError";
};
var bitsView = new DataView(new ArrayBuffer(8));
var MAX_SMALL_BIN_EXP = 62;
var TWO_53 = 2 ** 53;
var N5_BITS = Array.from({ length: 27 }, (_, k) => k === 0 ? 0 : (5n ** BigInt(k)).toString(2).length);
var n5Bits = (k) => k < 27 ? N5_BITS[k] : k * 3;
var POW5 = [];
var pow5 = (k) => POW5[k] ?? (POW5[k] = 5n ** BigInt(k));
var ctz32 = (v) => 31 - Math.clz32(v & -v);
var ZERO = { digits: "0", exp: 1 };
function javaDigits(a, compat) {
  if (a === 0) return ZERO;
  bitsView.setFloat64(0, a);
  const hi = bitsView.getUint32(0);
  const lo = bitsView.getUint32(4);
  const biased = hi >>> 20;
  const fhi = hi & 1048575;
  let binExp;
  let nSignificantBits;
  let tailZeros;
  if (biased === 0) {
    const bitLen = fhi !== 0 ? 64 - Math.clz32(fhi) : 32 - Math.clz32(lo);
    const shift = 53 - bitLen;
    binExp = 1 - shift - 1023;
    nSignificantBits = bitLen;
    tailZeros = (lo !== 0 ? ctz32(lo) : 32 + ctz32(fhi)) + shift;
  } else {
    binExp = biased - 1023;
    nSignificantBits = 53;
    tailZeros = lo !== 0 ? ctz32(lo) : 32 + ctz32(fhi | 1048576);
  }
  const nFractBits = 53 - tailZeros;
  const nTinyBits = Math.max(0, nFractBits - binExp - 1);
  if (nTinyBits === 0 && binExp <= MAX_SMALL_BIN_EXP) {
    if (a < TWO_53) return trimmed(String(a), 0);
    let value = BigInt(a);
    const p2 = binExp - nSignificantBits - 1;
    const insignificant = p2 > 1 ? Math.floor(p2 * Math.LOG10E * Math.LN2) : 0;
    if (insignificant > 0) {
      const pow10 = 10n ** BigInt(insignificant);
      const residue = value % pow10;
      value /= pow10;
      if (residue >= pow10 >> 1n) value++;
    }
    return trimmed(value.toString(), insignificant);
  }
  bitsView.setUint32(0, 1072693248 | fhi);
  const mantissa = biased === 0 ? a * 2 ** 1022 * 2 ** (-binExp - 1022) : bitsView.getFloat64(0);
  let decExp = Math.floor((mantissa - 1.5) * 0.289529654 + 0.176091259 + binExp * 0.301029995663981);
  const B5 = Math.max(0, -decExp);
  let B2 = B5 + nTinyBits + binExp;
  const S5 = Math.max(0, decExp);
  let S2 = S5 + nTinyBits;
  let M22 = B2 - nSignificantBits;
  B2 -= nFractBits - 1;
  const common = Math.min(B2, S2);
  B2 -= common;
  S2 -= common;
  M22 -= common;
  if (nFractBits === 1) M22 -= 1;
  if (M22 < 0) {
    B2 -= M22;
    S2 -= M22;
    M22 = 0;
  }
  const bBits = nFractBits + B2 + n5Bits(B5);
  const tenSBits = S2 + 1 + n5Bits(S5 + 1);
  const width = bBits < 32 && tenSBits < 32 ? 32 : bBits < 64 && tenSBits < 64 ? 64 : 0;
  const overflowFree = width === 0 || tenSBits <= width - 5;
  if (overflowFree && nFractBits > 1 && a < TWO_53) {
    const shortest = a.toExponential();
    const e = shortest.indexOf("e");
    const digits2 = e === 1 ? shortest[0] : shortest[0] + shortest.slice(2, e);
    const exp2 = Number(shortest.slice(e + 1)) + 1;
    const k = exp2 - digits2.length;
    if ((digits2.length > 1 || compat && exp2 > -2 && exp2 < 9) && (digits2.length <= 15 || k >= 0 || BigInt(digits2) % pow5(-k) !== 0n)) {
      return { digits: digits2, exp: exp2 };
    }
  }
  const wrap = width === 0 ? (v) => v : (v) => BigInt.asIntN(width, v);
  bitsView.setFloat64(0, a);
  const fract = bitsView.getBigUint64(0) & 0xfffffffffffffn | (biased === 0 ? 0n : 1n << 52n);
  const odd = fract >> BigInt(biased === 0 ? tailZeros - (53 - nSignificantBits) : tailZeros);
  let b = odd * pow5(B5) << BigInt(B2);
  const s = pow5(S5) << BigInt(S2);
  let m = pow5(B5) << BigInt(M22);
  const tens = s * 10n;
  let digits = "";
  let q = b / s;
  b = 10n * (b % s);
  m *= 10n;
  let low = b < m;
  let high = wrap(b + m) > tens;
  if (q === 0n && !high) decExp--;
  else digits += q;
  if (!compat || decExp < -3 || decExp >= 8) low = high = false;
  while (!low && !high) {
    q = b / s;
    b = 10n * (b % s);
    m = wrap(m * 10n);
    if (width !== 0 && m <= 0n) low = high = true;
    else {
      low = b < m;
      high = wrap(b + m) > tens;
    }
    digits += q;
  }
  let exp = decExp + 1;
  if (high) {
    const diff = width === 0 ? low ? 2n * b - tens : 0n : wrap(wrap(b << 1n) - tens);
    const last = digits.charCodeAt(digits.length - 1) - 48;
    if (!low || diff > 0n || diff === 0n && (last & 1) === 1) {
      const up = roundUpLast(digits);
      digits = up.digits;
      exp += up.carry;
    }
  }
  return { digits, exp };
}
function trimmed(text, extra) {
  let end = text.length;
  while (end > 1 && text.charCodeAt(end - 1) === 48) end--;
  return { digits: text.slice(0, end), exp: text.length + extra };
}
function roundUpLast(digits) {
  let i = digits.length - 1;
  while (i >= 0 && digits[i] === "9") i--;
  if (i < 0) return { digits: "1" + "0".repeat(digits.length - 1), carry: 1 };
  return { digits: digits.slice(0, i) + String.fromCharCode(digits.charCodeAt(i) + 1) + "0".repeat(digits.length - 1 - i), carry: 0 };
}
function javaDoubleToString(x) {
  if (x !== x) return "NaN";
  if (x === Infinity) return "Infinity";
  if (x === -Infinity) return "-Infinity";
  const sign = x < 0 || Object.is(x, -0) ? "-" : "";
  if (x === 0) return sign + "0.0";
  const { digits, exp } = javaDigits(Math.abs(x), true);
  const n = digits.length;
  if (exp > 0 && exp < 8) {
    if (n <= exp) return sign + digits + "0".repeat(exp - n) + ".0";
    return sign + digits.slice(0, exp) + "." + digits.slice(exp);
  }
  if (exp <= 0 && exp > -3) return sign + "0." + "0".repeat(-exp) + digits;
  return sign + digits[0] + "." + (n > 1 ? digits.slice(1) : "0") + "E" + (exp - 1);
}
function applyPrecision(d, keep) {
  const { digits, exp } = d;
  if (keep >= digits.length || keep < 0) return d;
  if (keep === 0) return digits.charCodeAt(0) >= 53 ? { digits: "1", exp: exp + 1 } : { digits: "0", exp };
  const head = digits.slice(0, keep);
  if (digits.charCodeAt(keep) < 53) return { digits: head, exp };
  const up = roundUpLast(head);
  return { digits: up.digits, exp: exp + up.carry };
}
function fixedSlow(a, prec) {
  const d = javaDigits(a, false);
  const { digits, exp } = applyPrecision(d, d.exp + prec);
  let int;
  let frac2;
  if (exp > 0) {
    int = digits.length < exp ? digits + "0".repeat(exp - digits.length) : digits.slice(0, exp);
    frac2 = digits.slice(exp, exp + prec);
  } else {
    int = "0";
    frac2 = ("0".repeat(Math.min(-exp, prec)) + digits).slice(0, prec);
  }
  frac2 = frac2.padEnd(prec, "0");
  return prec > 0 ? int + "." + frac2 : int;
}
var POW10 = [1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15];
var ZEROS = POW10.map((_, i) => "0".repeat(i));
function javaFixed(x, prec) {
  const neg = x < 0 || x === 0 && 1 / x < 0;
  const a = neg ? -x : x;
  if (prec < POW10.length) {
    const p10 = POW10[prec];
    const scaled = a * p10;
    const floor = Math.floor(scaled);
    const off = scaled - floor - 0.5;
    if (scaled < TWO_53 && (off > 0 ? off : -off) > scaled * 45e-17) {
      const n = off > 0 ? floor + 1 : floor;
      const int = Math.floor(n / p10);
      if (prec === 0) return neg ? "-" + int : "" + int;
      const frac2 = "" + (n - int * p10);
      return (neg ? "-" : "") + int + "." + ZEROS[prec - frac2.length] + frac2;
    }
  }
  return (neg ? "-" : "") + fixedSlow(a, prec);
}
function scientific(a, prec) {
  if (a === 0) return [prec > 0 ? "0." + "0".repeat(prec) : "0", "+00"];
  const { digits, exp } = applyPrecision(javaDigits(a, false), prec + 1);
  const frac2 = digits.slice(1, prec + 1).padEnd(prec, "0");
  const e = exp - 1;
  return [prec > 0 ? digits[0] + "." + frac2 : digits[0], (e < 0 ? "-" : "+") + String(Math.abs(e)).padStart(2, "0")];
}
var SPEC = /%(\d+\$|<)?([-#+ 0,(]*)(\d+)?(\.\d+)?([tT])?(.)?/y;
var DATE_SUFFIXES = "HIklMSLNpzZsQBbhAaCYyjmdeRTrDFc";
var CONVERSIONS = "sSbBdfeEgGtT%n";
var JAVA_UNSUPPORTED = "hHcCoxXaA";
function parse(format) {
  const pieces = [];
  let literal = "";
  let ordinary = 0;
  let last = 0;
  let i = 0;
  while (i < format.length) {
    const pc = format.indexOf("%", i);
    if (pc < 0) {
      literal += format.slice(i);
      break;
    }
    literal += format.slice(i, pc);
    SPEC.lastIndex = pc;
    const m = SPEC.exec(format);
    const [text, idx, flags = "", w, p, t, c] = m;
    i = pc + text.length;
    const fail = (ex, detail) => {
      throw new JavaFormatError(ex, detail, format);
    };
    if (c === void 0) fail("UnknownFormatConversionException", `Conversion = '${t ?? "%"}'`);
    if (t !== void 0 && !DATE_SUFFIXES.includes(c)) fail("UnknownFormatConversionException", `Conversion = '${t}${c}'`);
    const conv = t !== void 0 ? t : c;
    if (!CONVERSIONS.includes(conv)) {
      if (JAVA_UNSUPPORTED.includes(conv)) fail("UnsupportedConversion", `'${conv}' is valid Java but not supported by osk-web`);
      fail("UnknownFormatConversionException", `Conversion = '${conv}'`);
    }
    for (let k = 0; k < flags.length; k++) if (flags.indexOf(flags[k]) !== k) fail("DuplicateFormatFlagsException", `Flags = '${flags[k]}'`);
    const width = w === void 0 ? -1 : Number(w);
    const precision = p === void 0 ? -1 : Number(p.slice(1));
    const lower = conv.toLowerCase();
    const spec = { text, flags, width, precision, conversion: t !== void 0 ? c : lower, date: t !== void 0, upper: conv !== lower };
    checkFlags(spec, t !== void 0 ? "t" : lower, fail);
    if (lower === "%" || lower === "n") {
      literal += lower === "n" ? "\n" : pad(spec, "%");
      continue;
    }
    let index;
    if (idx === "<") index = last;
    else if (idx !== void 0) index = Number(idx.slice(0, -1));
    else index = ++ordinary;
    if (idx !== void 0 && idx !== "<" && index === 0) fail("IllegalFormatArgumentIndexException", "Illegal format argument index = 0");
    if (index !== 1) fail("MissingFormatArgumentException", `Format specifier '${text}'`);
    last = index;
    if (literal) pieces.push(literal);
    literal = "";
    pieces.push(spec);
  }
  if (literal) pieces.push(literal);
  return pieces;
}
function checkFlags(s, kind, fail) {
  const bad = (allowed) => {
    for (const f of s.flags) if (!allowed.includes(f)) fail("FormatFlagsConversionMismatchException", `Conversion = ${kind === "t" ? s.conversion : kind}, Flags = ${f}`);
  };
  const needWidth = (flags) => {
    for (const f of flags) if (s.flags.includes(f) && s.width === -1) fail("MissingFormatWidthException", s.text);
  };
  const noPrecision = () => {
    if (s.precision !== -1) fail("IllegalFormatPrecisionException", String(s.precision));
  };
  const numeric = () => {
    needWidth("-0");
    if (s.flags.includes("+") && s.flags.includes(" ") || s.flags.includes("-") && s.flags.includes("0")) fail("IllegalFormatFlagsException", `Flags = '${s.flags}'`);
  };
  switch (kind) {
    case "s":
    case "b":
      bad("-");
      needWidth("-");
      return;
    case "t":
      noPrecision();
      bad("-");
      needWidth("-");
      return;
    case "d":
      numeric();
      noPrecision();
      bad("-+ 0,(");
      return;
    case "e":
      numeric();
      bad("-#+ 0(");
      return;
    case "g":
      numeric();
      bad("-+ 0,(");
      return;
    case "f":
      numeric();
      return;
    case "%":
      noPrecision();
      if (s.flags !== "" && s.flags !== "-") fail("IllegalFormatFlagsException", `Flags = '${s.flags}'`);
      needWidth("-");
      return;
    default:
      noPrecision();
      if (s.width !== -1) fail("IllegalFormatWidthException", String(s.width));
      if (s.flags !== "") fail("IllegalFormatFlagsException", `Flags = '${s.flags}'`);
  }
}
function pad(s, text) {
  if (text.length >= s.width) return text;
  return s.flags.includes("-") ? text.padEnd(s.width, " ") : text.padStart(s.width, " ");
}
function signed(s, neg, magnitude, suffix = "") {
  const f = s.flags;
  const paren = neg && f.includes("(");
  let lead = neg ? paren ? "(" : "-" : f.includes("+") ? "+" : f.includes(" ") ? " " : "";
  let mag = magnitude;
  if (f.includes(",")) {
    const dot = mag.indexOf(".");
    const end = dot < 0 ? mag.length : dot;
    mag = mag.slice(0, end).replace(/\B(?=(\d{3})+$)/g, ",") + mag.slice(end);
  }
  if (f.includes("0")) {
    const room = s.width - (paren ? 1 : 0) - suffix.length - lead.length;
    if (mag.length < room) mag = "0".repeat(room - mag.length) + mag;
  }
  lead += mag + suffix;
  return paren ? lead + ")" : lead;
}
function formatDouble(s, x) {
  if (x !== x) return s.upper ? "NAN" : "NaN";
  const neg = x < 0 || Object.is(x, -0);
  const a = Math.abs(x);
  if (a === Infinity) return signed({ ...s, flags: s.flags.replace(/[0,]/g, "") }, neg, s.upper ? "INFINITY" : "Infinity");
  const prec = s.precision === -1 ? 6 : s.precision;
  const hash = s.flags.includes("#");
  switch (s.conversion) {
    case "f": {
      const mag = javaFixed(a, prec);
      return signed(s, neg, hash && prec === 0 ? mag + "." : mag);
    }
    case "e": {
      const [mant, e] = scientific(a, prec);
      return signed(s, neg, hash && prec === 0 ? mant + "." : mant, (s.upper ? "E" : "e") + e);
    }
    default: {
      const p = prec === 0 ? 1 : prec;
      const e = a === 0 ? 1 : applyPrecision(javaDigits(a, false), p).exp;
      if (a === 0 || e >= -3 && e <= p) return signed(s, neg, javaFixed(a, p - e));
      const [mant, ex] = scientific(a, p - 1);
      return signed(s, neg, mant, (s.upper ? "E" : "e") + ex);
    }
  }
}
var MONTHS = ["January", "February", "March", "April", "May", "June", "July", "August", "September", "October", "November", "December"];
var DAYS = ["Sunday", "Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday"];
var two = (n) => n < 10 ? "0" + n : String(n);
var three = (n) => n < 10 ? "00" + n : n < 100 ? "0" + n : String(n);
function formatDate(c, d) {
  const ms = d.getTime();
  const hour = d.getUTCHours();
  const h12 = hour % 12 === 0 ? 12 : hour % 12;
  const year = d.getUTCFullYear();
  switch (c) {
    case "H":
      return two(hour);
    case "I":
      return two(h12);
    case "k":
      return String(hour);
    case "l":
      return String(h12);
    case "M":
      return two(d.getUTCMinutes());
    case "S":
      return two(d.getUTCSeconds());
    case "L":
      return three(d.getUTCMilliseconds());
    case "N":
      return three(d.getUTCMilliseconds()) + "000000";
    case "p":
      return hour < 12 ? "am" : "pm";
    case "z":
      return "+0000";
    case "Z":
      return "UTC";
    case "s":
      return String(Math.trunc(ms / 1e3));
    case "Q":
      return String(ms);
    case "B":
      return MONTHS[d.getUTCMonth()];
    case "b":
    case "h":
      return MONTHS[d.getUTCMonth()].slice(0, 3);
    case "A":
      return DAYS[d.getUTCDay()];
    case "a":
      return DAYS[d.getUTCDay()].slice(0, 3);
    case "C":
      return two(Math.floor(year / 100));
    case "Y":
      return String(year).padStart(4, "0");
    case "y":
      return two(year % 100);
    case "j":
      return three(Math.floor((ms - Date.UTC(year, 0, 1)) / 864e5) + 1);
    case "m":
      return two(d.getUTCMonth() + 1);
    case "d":
      return two(d.getUTCDate());
    case "e":
      return String(d.getUTCDate());
    case "R":
      return formatDate("H", d) + ":" + formatDate("M", d);
    case "T":
      return formatDate("R", d) + ":" + formatDate("S", d);
    case "r":
      return formatDate("I", d) + ":" + formatDate("M", d) + ":" + formatDate("S", d) + " " + formatDate("p", d).toUpperCase();
    case "D":
      return formatDate("m", d) + "/" + formatDate("d", d) + "/" + formatDate("y", d);
    case "F":
      return formatDate("Y", d) + "-" + formatDate("m", d) + "-" + formatDate("d", d);
    default:
      return `${formatDate("a", d)} ${formatDate("b", d)} ${formatDate("d", d)} ${formatDate("T", d)} UTC ${formatDate("Y", d)}`;
  }
}
function accepts(s, type) {
  if (s.date) return type === "long";
  switch (s.conversion) {
    case "s":
    case "b":
      return true;
    case "d":
      return type === "int" || type === "long";
    default:
      return type === "double";
  }
}
function formatOne(s, v, type) {
  const c = s.conversion;
  let text;
  if (c === "b") text = v === null ? "false" : type === "boolean" ? String(v) : "true";
  else if (v === null) text = "null";
  else if (s.date) {
    const date = formatDate(c, new Date(v));
    return pad(s, s.upper ? date.toUpperCase() : date);
  } else if (c === "s") text = type === "double" ? javaDoubleToString(v) : String(v);
  else if (c === "d") return pad(s, signed(s, v < 0, String(Math.abs(v))));
  else return pad(s, formatDouble(s, v));
  if (s.precision !== -1) text = text.slice(0, s.precision);
  return pad(s, s.upper ? text.toUpperCase() : text);
}
function compileJavaFormat(format, type) {
  const pieces = parse(format);
  const mismatch = pieces.find((p) => typeof p !== "string" && !accepts(p, type));
  if (mismatch) {
    const err = new JavaFormatError("IllegalFormatConversionException", `${mismatch.conversion} != ${BOXED[type]}`, format);
    return (v) => {
      if (v !== null) throw err;
      return pieces.map((p) => typeof p === "string" ? p : formatOne(p, null, type)).join("");
    };
  }
  if (format === MISSION_TIME_FORMAT && type === "long") return (v) => v === null ? "nullTnull:null:null.null" : formatDateTimeMs(v);
  if (pieces.length === 1 && typeof pieces[0] !== "string") {
    const s = pieces[0];
    if (s.conversion === "f" && s.flags === "" && type === "double") {
      const prec = s.precision === -1 ? 6 : s.precision;
      return (v) => {
        const x = v;
        const text = x === x && x - x === 0 ? javaFixed(x, prec) : v === null ? "null" : formatDouble(s, x);
        return text.length >= s.width ? text : text.padStart(s.width, " ");
      };
    }
    return (v) => formatOne(s, v, type);
  }
  if (pieces.length === 1) {
    const text = pieces[0];
    return () => text;
  }
  return (v) => {
    let out = "";
    for (const p of pieces) out += typeof p === "string" ? p : formatOne(p, v, type);
    return out;
  };
}
function checkJavaFormat(format, type) {
  const pieces = parse(format);
  for (const p of pieces) {
    if (typeof p !== "string" && !accepts(p, type)) throw new JavaFormatError("IllegalFormatConversionException", `${p.conversion} != ${BOXED[type]}`, format);
  }
}
var MISSION_TIME_FORMAT = "%1$tFT%1$tH:%1$tM:%1$tS.%1$tL";
var cachedDay = NaN;
var cachedDayText = "";
function formatDateTimeMs(ms) {
  const day = Math.floor(ms / 864e5);
  if (day !== cachedDay) {
    cachedDay = day;
    cachedDayText = formatDate("F", new Date(day * 864e5)) + "T";
  }
  let t = ms - day * 864e5;
  const h = Math.floor(t / 36e5);
  t -= h * 36e5;
  const m = Math.floor(t / 6e4);
  t -= m * 6e4;
  const sec = Math.floor(t / 1e3);
  return cachedDayText + two(h) + ":" + two(m) + ":" + two(sec) + "." + three(t - sec * 1e3);
}

// worker/kernel/build.ts
var KernelSettings = class {
  systemDescription = null;
  caseDescription = null;
  noteDescription = null;
  numMethod = null;
  debug = false;
  relAccuracy = 0;
  absAccuracy = 0;
};
var KERNEL_VARIABLES = {
  systemDescription: { type: "String", access: "manipulatable" },
  caseDescription: { type: "String", access: "manipulatable" },
  noteDescription: { type: "String", access: "manipulatable" },
  numMethod: { type: "String", access: "manipulatable" },
  debug: { type: "boolean", access: "manipulatable" },
  relAccuracy: { type: "double", access: "manipulatable" },
  absAccuracy: { type: "double", access: "manipulatable" }
};
var KERNEL_CLASS = "org.opensimkit.Kernel";
var SET_SYNTAX = /^([^=[\]]+)\.([A-Za-z_$][\w$]*)(?:\[(\d+)\])?=(.*)$/s;
function parseSets(sets2) {
  return sets2.map((text) => {
    const m = SET_SYNTAX.exec(text);
    if (!m) throw new OskInputError(`--set "${text}": expected MODEL.VARIABLE=VALUE or MODEL.VARIABLE[i]=VALUE`);
    const o = { instance: m[1], variable: m[2], value: m[4], text, used: false };
    return m[3] === void 0 ? o : { ...o, index: Number(m[3]) };
  });
}
var Registry = class {
  map = /* @__PURE__ */ new Map();
  sorted = null;
  add(i) {
    this.map.set(i.name, { ...i, variables: Object.assign(/* @__PURE__ */ Object.create(null), i.variables) });
    this.sorted = null;
  }
  get(name) {
    return this.map.get(name);
  }
  names() {
    return this.sorted ??= [...this.map.keys()].sort();
  }
};
function buildSystem(config, options) {
  const ctx = { config, options, log: options.log, overrides: parseSets(options.sets ?? []), registry: new Registry() };
  const { kernel, time } = configureKernel(ctx);
  const allModels = [];
  const models = instantiateModels(ctx, kernel, time, allModels);
  checkOverridesUsed(ctx);
  connectPorts(ctx, models);
  const links = linkProviderSubscriber(ctx);
  const topMeshes = linkMeshes(config.meshes, (name) => models.get(name)?.model, ctx.log);
  const columns = logColumns(ctx);
  const sortedModels = [...models.values()].map((m) => m.model).sort((a, b) => a.name < b.name ? -1 : a.name > b.name ? 1 : 0);
  allModels.push(...sortedModels);
  const stepFlag = (m, f) => m.constructor.descriptor[f];
  return {
    kernel,
    time,
    models: sortedModels,
    timeStepModels: sortedModels.filter((m) => stepFlag(m, "timeStep")),
    regulStepModels: sortedModels.filter((m) => stepFlag(m, "regulStep")),
    topMeshes,
    providerSubscriber: new ProviderSubscriberTable(links),
    columns,
    logOutput: config.logOutput,
    instances: ctx.registry
  };
}
function configureKernel(ctx) {
  const { config, registry } = ctx;
  const kernel = new KernelSettings();
  const time = new TimeHandler();
  registry.add({ name: "SimKernel", className: KERNEL_CLASS, kind: "kernel", variables: KERNEL_VARIABLES, callables: [], target: kernel });
  registry.add({ name: "timeHandler", className: TIME_HANDLER_CLASS, kind: "timeHandler", variables: TIME_HANDLER_VARIABLES, callables: [], target: time });
  applyVariables(ctx, "SimKernel", kernel, KERNEL_VARIABLES, config.system.kernel);
  applyVariables(ctx, "timeHandler", time, TIME_HANDLER_VARIABLES, config.system.timeHandler);
  try {
    time.init();
  } catch (e) {
    throw new OskInputError(`timeHandler: ${e.message}`, config.system.pos);
  }
  if (!(time.stepSize > 0)) throw new OskInputError(`timeHandler.stepSize must be > 0 ms (is ${time.stepSize})`, config.system.pos);
  if (!ctx.options.profile.quirks.firstRowAtUnixEpoch) time.publishStartTime();
  return { kernel, time };
}
function instantiateModels(ctx, kernel, time, allModels) {
  const { quirks, library } = ctx.options.profile;
  const modelCtx = { time, log: ctx.log, ...tolerances(kernel, quirks.fixedAccuracy), quirks, models: allModels };
  const models = /* @__PURE__ */ new Map();
  for (const mc of ctx.config.models) {
    if (models.has(mc.name)) throw new OskInputError(`duplicate model name "${mc.name}"`, mc.pos);
    const cls = library.get(mc.className);
    if (!cls) throw new OskInputError(`model "${mc.name}": unknown model class "${mc.className}"`, mc.pos);
    const model = new cls(mc.name, modelCtx);
    const specs = allVariables(cls.descriptor);
    applyVariables(ctx, mc.name, model, specs, mc.variables);
    try {
      model.init();
    } catch (e) {
      throw new OskInputError(`model "${mc.name}": init failed: ${e.message}`, mc.pos);
    }
    models.set(mc.name, { model, cls, config: mc });
    ctx.registry.add({ name: mc.name, className: cls.descriptor.className, kind: "model", variables: specs, callables: ["init", ...cls.descriptor.callables ?? []], target: model });
  }
  return models;
}
function checkOverridesUsed(ctx) {
  for (const o of ctx.overrides) {
    if (!o.used) throw new OskInputError(`--set "${o.text}": there is no model "${o.instance}" in the input file`);
  }
}
function connectPorts(ctx, models) {
  const connected = /* @__PURE__ */ new Map();
  for (const c of ctx.config.connections) {
    const portType = own(PORT_CLASS_NAMES, c.className);
    if (!portType) throw new OskInputError(`connection "${c.name}": unknown port class "${c.className}"`, c.pos);
    const port = createPort(portType, c.name);
    applyVariables(ctx, c.name, port, portVariables(portType), c.variables);
    for (const end of [c.from, c.to]) {
      if (end.model === "null") continue;
      const entry = models.get(end.model);
      if (!entry) throw new OskInputError(`connection "${c.name}": unknown model "${end.model}"`, end.pos);
      const spec = own(entry.cls.descriptor.ports, end.port);
      if (!spec) {
        const known = Object.keys(entry.cls.descriptor.ports).join(", ") || "none";
        throw new OskInputError(`connection "${c.name}": model "${end.model}" has no port "${end.port}" (ports: ${known})`, end.pos);
      }
      if (spec.type !== portType) {
        throw new OskInputError(`connection "${c.name}" is a ${portType}, but port "${end.model}.${end.port}" is a ${spec.type}`, end.pos);
      }
      const key = `${end.model}.${end.port}`;
      const previous = connected.get(key);
      if (previous) throw new OskInputError(`port "${key}" is connected twice (connections "${previous}" and "${c.name}")`, end.pos);
      connected.set(key, c.name);
      entry.model[end.port] = port;
      ctx.registry.add({ name: key, className: PORT_JAVA_CLASS[portType], kind: "port", variables: portVariables(portType), callables: [], target: port });
    }
  }
  for (const { model, cls, config: mc } of models.values()) {
    for (const [portName, spec] of Object.entries(cls.descriptor.ports)) {
      if (!spec.optional && !connected.has(`${model.name}.${portName}`)) {
        throw new OskInputError(`model "${model.name}": port "${portName}" (${spec.type}) is not connected`, mc.pos);
      }
    }
  }
}
function variableOf(ctx, instanceName, variable, pos, role, anyInstance = false) {
  const inst = ctx.registry.get(instanceName);
  if (!inst || !anyInstance && inst.kind !== "model") throw new OskInputError(`${role}: unknown model "${instanceName}"`, pos);
  const spec = own(inst.variables, variable);
  if (!spec) throw new OskInputError(`${role}: model "${instanceName}" has no variable "${variable}"`, pos);
  return { target: inst.target, spec };
}
function linkProviderSubscriber(ctx) {
  const links = [];
  for (const e of ctx.config.providerSubscriber) {
    const p = variableOf(ctx, e.provider.model, e.provider.variable, e.provider.pos, `provider of entry "${e.name}"`);
    for (const s of e.subscribers) {
      const sub = variableOf(ctx, s.model, s.variable, s.pos, `subscriber of entry "${e.name}"`);
      if (sub.spec.access !== "manipulatable") {
        throw new OskInputError(`entry "${e.name}": subscriber ${s.model}.${s.variable} is readable only`, s.pos);
      }
      if (sub.spec.type !== p.spec.type) {
        throw new OskInputError(`entry "${e.name}": provider ${e.provider.model}.${e.provider.variable} is ${p.spec.type}, subscriber ${s.model}.${s.variable} is ${sub.spec.type}`, s.pos);
      }
      if (isArrayType(p.spec.type)) {
        const pl = p.target[e.provider.variable].length;
        const sl = sub.target[s.variable].length;
        if (pl !== sl) throw new OskInputError(`entry "${e.name}": provider array has length ${pl}, subscriber array ${sl}`, s.pos);
      }
      links.push({ name: e.name, provider: p.target, providerField: e.provider.variable, subscriber: sub.target, subscriberField: s.variable });
    }
  }
  return links;
}
function logColumns(ctx) {
  const columns = [];
  for (const e of ctx.config.logOutput?.entries ?? []) {
    const { target, spec } = variableOf(ctx, e.model, e.variable, e.pos, "logOutput entry", true);
    if (isArrayType(spec.type)) throw new OskInputError(`logOutput entry: ${e.model}.${e.variable} is an array; log one element per column is not supported by OSK tables`, e.pos);
    const format = e.format ?? "%s";
    const javaType = spec.type;
    try {
      checkColumnFormat(format);
      checkJavaFormat(format, javaType);
    } catch (err) {
      throw new OskInputError(`logOutput entry ${e.model}.${e.variable}: ${err.message}`, e.pos);
    }
    columns.push({ header: e.header ?? `${e.model}-${e.variable}`.toUpperCase(), format, model: e.model, variable: e.variable, spec, target });
  }
  return columns;
}
var MAX_FORMAT_WIDTH = 1e3;
function checkColumnFormat(format) {
  for (const m of format.matchAll(/%(?:\d+\$)?[-#+ 0,(<]*(\d+)?(?:\.(\d+))?([a-zA-Z%])?/g)) {
    const [spec, width, precision, conversion] = m;
    for (const [what, n] of [["width", width], ["precision", precision]]) {
      if (n !== void 0 && Number(n) > MAX_FORMAT_WIDTH) throw new Error(`"${spec}": ${what} ${n} is more than ${MAX_FORMAT_WIDTH}`);
    }
    if (conversion === "n") throw new Error(`"${spec}" is a line break, which would break the table's rows`);
  }
}
function applyVariables(ctx, owner, target, specs, vars) {
  for (const v of vars) {
    const spec = own(specs, v.name);
    if (!spec) {
      const msg = `${owner} has no variable "${v.name}"`;
      if (ctx.options.lenient) {
        ctx.log.warn(`${v.pos.file}:${v.pos.line}: ${msg}; ignored (--lenient)`, owner);
        continue;
      }
      throw new OskInputError(`${msg} (use --lenient to ignore unknown variables)`, v.pos);
    }
    if (spec.access !== "manipulatable") {
      throw new OskInputError(`${owner}.${v.name} is readable only and cannot be set in the input file`, v.pos);
    }
    setFromConfig(owner, target, v, spec);
  }
  for (const o of ctx.overrides) if (o.instance === owner) applyOverride(o, target, specs);
}
function applyOverride(o, target, specs) {
  o.used = true;
  const spec = own(specs, o.variable);
  if (!spec) throw new OskInputError(`--set "${o.text}": ${o.instance} has no variable "${o.variable}"`);
  if (spec.access !== "manipulatable") throw new OskInputError(`--set "${o.text}": ${o.instance}.${o.variable} is readable only`);
  try {
    if (o.index !== void 0) {
      if (!isArrayType(spec.type)) throw new Error(`${o.variable} is not an array`);
      const arr = target[o.variable];
      if (o.index >= arr.length) throw new Error(`index ${o.index} is out of bounds (length ${arr.length})`);
      const copy = arr.map(String);
      copy[o.index] = o.value.trim();
      setArray(target, o.variable, spec, copy);
    } else if (isArrayType(spec.type)) {
      setArray(target, o.variable, spec, o.value.trim().split(/\s+/));
    } else {
      setScalar(target, o.variable, spec, o.value);
    }
  } catch (e) {
    throw new OskInputError(`--set "${o.text}": ${e.message}`);
  }
}
function setFromConfig(owner, target, v, spec) {
  try {
    if (isArrayType(spec.type)) {
      if (v.values === void 0) throw new Error(`is an array of length ${spec.length ?? "?"}; give it with length="${spec.length ?? "n"}"`);
      setArray(target, v.name, spec, v.values);
    } else {
      if (v.values !== void 0) throw new Error("is not an array, but was given with a length attribute");
      setScalar(target, v.name, spec, v.value);
    }
  } catch (e) {
    throw new OskInputError(`${owner}.${v.name}: ${e.message}`, v.pos);
  }
}
function tolerances(kernel, fixed) {
  if (fixed || !(kernel.relAccuracy > 0) && !(kernel.absAccuracy > 0)) return { epsrel: 0.05, epsabs: 0.05 };
  return { epsrel: Math.max(kernel.relAccuracy, 0), epsabs: Math.max(kernel.absAccuracy, 0) };
}

// worker/kernel/log.ts
var SimLog = class {
  constructor(minLevel = "info") {
    this.minLevel = minLevel;
  }
  minLevel;
  sinks = [];
  /** Repeated identical warnings (e.g. the JKC index warning every step) are counted, not stored. */
  counts = /* @__PURE__ */ new Map();
  addSink(sink) {
    this.sinks.push(sink);
    return () => {
      const i = this.sinks.indexOf(sink);
      if (i >= 0) this.sinks.splice(i, 1);
    };
  }
  debug(text, source) {
    this.write("debug", text, source);
  }
  info(text, source) {
    this.write("info", text, source);
  }
  warn(text, source) {
    this.write("warn", text, source);
  }
  error(text, source) {
    this.write("error", text, source);
  }
  /**
   * A warning OSK writes on every step (e.g. "Indices out of bounds in JKCParams"): reported the
   * first time only, then counted, so a long run does not flood the log or grow memory.
   */
  warnOnce(text, source) {
    const key = `${source ?? ""}\0${text}`;
    const n = this.counts.get(key) ?? 0;
    this.counts.set(key, n + 1);
    if (n === 0) this.write("warn", `${text} (reported once; repeats are counted)`, source);
  }
  /** The counted warnings (for a snapshot, so a restored run does not report them again). */
  repeats() {
    return [...this.counts];
  }
  restoreRepeats(entries) {
    this.counts.clear();
    for (const [key, n] of entries) this.counts.set(key, n);
  }
  repeatCount(text, source) {
    return this.counts.get(`${source ?? ""}\0${text}`) ?? 0;
  }
  write(level, text, source) {
    if (RANK[level] < RANK[this.minLevel]) return;
    const m = source === void 0 ? { level, text } : { level, text, source };
    for (const s of this.sinks) s(m);
  }
};
var RANK = { debug: 0, info: 1, warn: 2, error: 3 };

// worker/kernel/table-writer.ts
var MS_PER = [864e5, 36e5, 6e4, 1e3, 1];
var UNITS = ["d", "h", "m", "s", "mu"];
var TableWriter = class {
  /** As in OSK, the mission time is an ordinary column (the XML's timeHandler entry). */
  constructor(opts, columns) {
    this.opts = opts;
    this.columns = columns;
    this.formatters = columns.map((c) => compileJavaFormat(c.format, c.javaType));
    this.delimiter = opts.delimiter === "\\t" ? "	" : opts.delimiter;
    this.newline = opts.newline ?? "\n";
    this.factor = opts.factor > 0 ? Math.trunc(opts.factor) : 1;
    this.padding = columns.map(() => "");
    this.headers = columns.map((c) => c.header);
  }
  opts;
  columns;
  formatters;
  delimiter;
  newline;
  factor;
  /** Spaces before each value when alignHeader found the header longer than the value. */
  padding;
  headers;
  stepcount = 1;
  rows = 0;
  startTime = 0;
  position() {
    return { stepcount: this.stepcount, headers: [...this.headers], padding: [...this.padding], rows: this.rows };
  }
  /** Continues at a snapshot's position; the header (if still to be written) is the saved one. */
  resume(p, writeHeader) {
    this.stepcount = p.stepcount;
    this.headers = [...p.headers];
    this.padding = [...p.padding];
    this.rows = p.rows;
    if (writeHeader) this.writeHeader(true);
  }
  /** tabInit: the preamble and the header line (line 8); alignment is measured on the current values. */
  writeHeader(resumed = false) {
    const nl = this.newline;
    const o = this.opts;
    this.startTime = o.now();
    if (!resumed && o.alignHeader) {
      this.headers = this.columns.map((c, i) => {
        const d = c.header.length - this.formatters[i](c.read()).length;
        this.padding[i] = d > 0 ? " ".repeat(d) : "";
        return d < 0 ? " ".repeat(-d) + c.header : c.header;
      });
    }
    const headers = this.headers;
    o.write(
      `OpenSimKit output file created by ${o.programName}${nl}Start time: ${formatDateTimeMs(this.startTime)}${nl}System: ${o.systemDescription}${nl}Case:   ${o.caseDescription}${nl}Note:   ${o.noteDescription}${nl}` + nl + `Result-table:${nl}` + headers.join(this.delimiter) + nl
    );
  }
  /** The row after the initial iteration, before any time step. */
  writeFirstRow() {
    this.writeRow();
  }
  /** tabIntervalWrite: rows after steps factor, 2·factor, … */
  afterStep() {
    if (this.stepcount === this.factor) {
      this.writeRow();
      this.stepcount = 0;
    }
    this.stepcount++;
  }
  /** tabEndWrite: a row with the current values (unless there is no state worth a row), then the footer. */
  writeEnd(withRow = true) {
    if (withRow) this.writeRow();
    const nl = this.newline;
    const end = this.opts.now();
    const elapsed = end - this.startTime;
    const duration = MS_PER.map((ms, i) => Math.trunc(elapsed / ms) + UNITS[i]).join(" ");
    this.opts.write(`${nl}End time: ${formatDateTimeMs(end)}${nl}Simulation duration: ${duration} ${nl}`);
  }
  writeRow() {
    if (this.opts.inWindow && !this.opts.inWindow()) return;
    const cols = this.columns;
    let row = "";
    for (let i = 0; i < cols.length; i++) {
      if (i > 0) row += this.delimiter;
      row += this.padding[i] + this.formatters[i](cols[i].read());
    }
    this.rows++;
    this.opts.write(row + this.newline);
  }
};

// worker/kernel/telemetry-layout.ts
var NUMERIC_TYPES = /* @__PURE__ */ new Set(["double", "int", "long", "boolean"]);
var TelemetryLayout = class {
  constructor(instances, logged) {
    this.instances = instances;
    this.sources = [...logged];
    this._columns = logged.map((s) => s.column);
  }
  instances;
  sources;
  _columns;
  listeners = [];
  get columns() {
    return this._columns;
  }
  /** Adds a numeric scalar variable of any instance; an existing column is returned as it is. */
  subscribe(instance, variable) {
    const existing = this._columns.find((c) => c.model === instance && c.variable === variable);
    if (existing) return existing;
    const inst = this.instances.get(instance);
    if (!inst) throw new Error(`The instance "${instance}" is unknown!`);
    const spec = own(inst.variables, variable);
    if (!spec) throw new Error(`The field "${variable}" does not exist in class "${inst.className}"!`);
    if (spec.type.endsWith("[]")) throw new Error(`The field "${variable}" of class "${inst.className}" is an array; only scalar fields can be subscribed to!`);
    if (!NUMERIC_TYPES.has(spec.type)) throw new Error(`The field "${variable}" of class "${inst.className}" is not numeric (${spec.type}) and cannot be subscribed to!`);
    const header = `${instance}-${variable}`.toUpperCase();
    const column = spec.unit === void 0 ? { header, model: instance, variable } : { header, model: instance, variable, unit: spec.unit };
    this.sources.push({ column, target: inst.target });
    this._columns = [...this._columns, column];
    for (const l of this.listeners) l(this._columns);
    return column;
  }
  onLayout(listener) {
    return addListener(this.listeners, listener);
  }
  /** Writes the current value of every column; `values` has one slot per column. */
  read(values) {
    const s = this.sources;
    for (let i = 0; i < s.length; i++) values[i] = toFrameNumber(s[i].target[s[i].column.variable]);
  }
};
function addListener(list, item) {
  list.push(item);
  return () => {
    const i = list.indexOf(item);
    if (i >= 0) list.splice(i, 1);
  };
}
function toFrameNumber(v) {
  return typeof v === "number" ? v : typeof v === "boolean" ? v ? 1 : 0 : NaN;
}

// worker/physics/helium.ts
function heliumState() {
  return { eta: 0, nue: 0, z: 0, rho: 0, lambda: 0, pPa: NaN, tK: NaN };
}
var R_HELIUM = 2077;
var CV_HELIUM = 3146.5;
var CP_HELIUM = 5223.2;
var XI = 671741.8271;
var ROKR = 69.45;
var LR = 1.38;
var GAMMA = 323.4165875;
var FQ0_BASE = 1.22 * Math.pow(LR, 0.15);
var LAMBDA_EXCESS_DIVISOR = GAMMA * Math.pow(0.301, 5);
function compressibilityFactor(tK) {
  const f = 1913688e-9 - 8520942e-12 * tK + 1358845e-14 * Math.pow(tK, 2);
  return f - 4595341e-18 * Math.pow(tK, 3);
}
function signOf(x) {
  return x >= 0 ? 1 : -1;
}
function helium(pPa, tK, out) {
  if (out && out.pPa === pPa && out.tK === tK) return out;
  const r = out ?? heliumState();
  r.pPa = pPa;
  r.tK = tK;
  const pBar = pPa / 1e5;
  const pred = pBar / 2.27;
  const tred = tK / 5.19;
  let xi0 = 0.807 * Math.pow(tred, 0.618) - 0.357 * Math.exp(-0.449 * tred);
  xi0 = xi0 + 0.018;
  const fq0 = FQ0_BASE * (1 + 385e-5 * Math.pow(Math.pow(tred - 12, 2), 0.2498126) * signOf(tred - 12));
  const eta0 = xi0 * fq0 / XI;
  const a = 1245e-6 * Math.exp(5.1726 * Math.pow(tred, -0.3286)) / tred;
  const b = a * (1.6553 * tred - 1.2723);
  const c = 0.4489 / tred;
  const d = 1.7368 * Math.exp(2.231 * Math.pow(tred, -7.6351)) / tred;
  const e = 1.3088;
  const f = 0.9425 * Math.exp(-0.1853 * Math.pow(tred, 0.4489));
  const xi = xi0 * (1 + a * Math.pow(pred, e) / (b * Math.pow(pred, f) + Math.pow(1 + c * Math.pow(pred, d), -1)));
  const fq = 1 + (fq0 - 1) * (Math.pow(xi / xi0, -1) - 7e-3 * Math.pow(Math.log(xi / xi0), 4));
  r.eta = xi * fq / XI;
  r.z = 1 + compressibilityFactor(tK) * pBar;
  r.rho = pBar * 1e5 / (R_HELIUM * tK * r.z);
  const lambda0 = eta0 * 2.5 * CV_HELIUM * 0.99;
  const rhoRed = r.rho / ROKR;
  r.lambda = lambda0 + 0.121 * (Math.exp(0.15 * rhoRed) - 1) / LAMBDA_EXCESS_DIVISOR;
  r.nue = r.eta / r.rho;
  return r;
}

// worker/physics/helium-jkc.ts
var KOEFF = [
  [0.02423013, 0.02392126, 0.02398876, 0.0252027, 0.02554027, 0.02616685, 0.02680521, 0.02769804, 0.02786347],
  [3354024e-10, 346115e-9, 3504475e-10, 336523e-9, 3367276e-10, 332186e-9, 3271426e-10, 3175929e-10, 3205922e-10],
  [-1263466e-12, -13317e-10, -1365671e-12, -1304549e-12, -1317771e-12, -1306084e-12, -1290667e-12, -1250196e-12, -1278945e-12],
  [231579e-14, 2473935e-15, 255962e-14, 2446718e-15, 2490386e-15, 2481965e-15, 2464073e-15, 2391366e-15, 2469772e-15],
  [-1661793e-18, -1785971e-18, -1857724e-18, -1785917e-18, -1828192e-18, -1832863e-18, -1829817e-18, -1785697e-18, -1854994e-18]
];
var POWERS = 5;
var NODES = 9;
var NODE_STEP_BAR = 40;
var JKC_INDEX_WARNING = "Indices out of bounds in JKCParams";
function jkcParam(i, j, log) {
  if (i >= 0 && i < POWERS && j > 0 && j < NODES) return KOEFF[i][j];
  const ci = i >= POWERS ? POWERS - 1 : i < 0 ? 0 : i;
  const cj = j >= NODES ? NODES - 1 : j < 0 ? 0 : j;
  log?.warnOnce(JKC_INDEX_WARNING, "HeliumJKC");
  return KOEFF[ci][cj];
}
function javaInt(x) {
  if (Number.isNaN(x)) return 0;
  if (x >= 2147483647) return 2147483647;
  if (x <= -2147483648) return -2147483648;
  return Math.trunc(x);
}
function nodePolynomial(j, tK, log) {
  let p = 0;
  for (let i = 0; i < POWERS; i++) p = p + jkcParam(i, j, log) * Math.pow(tK, i);
  return p;
}
function jouleKelvinCoefficient(pBar, tK, log) {
  const node = javaInt(pBar / NODE_STEP_BAR + 1);
  const lo = node <= NODES - 1 ? node - 1 : NODES - 2;
  const p1 = nodePolynomial(lo, tK, log);
  const p2 = nodePolynomial(lo + 1, tK, log);
  const jkc = p1 + (p2 - p1) * (pBar - (node - 1) * NODE_STEP_BAR) / NODE_STEP_BAR;
  return jkc * -1;
}

// worker/models/rocketpropulsion/gas-boundary.ts
function rejectsBoundaryDemand(out, where, model, log) {
  let bad = false;
  if (out.boundaryPressure >= 0) {
    log.info(`Error! Comp. '${model}': Pressure request on ${where} cannot be handled!`, model);
    bad = true;
  }
  if (out.boundaryTemperature >= 0) {
    log.info(`Error! Comp. '${model}': Temp. request on ${where} cannot be handled!`, model);
    bad = true;
  }
  return bad;
}
function demandMassflow(inPort, fluid, massflow) {
  inPort.setBoundary(fluid, NO_BOUNDARY, NO_BOUNDARY, massflow);
}
var GAS_LINE_PORTS = {
  inputPort: { type: "PureGasPort", direction: "in", description: "Gas inlet" },
  outputPort: { type: "PureGasPort", direction: "out", description: "Gas outlet" }
};
var LINE_GEOMETRY_VARIABLES = {
  innerDiameter: manipulatable.double("m", "Inner diameter"),
  length: manipulatable.double("m", "Length"),
  specificHeatCapacity: manipulatable.double("J/(kg*K)", "Specific heat capacity of the wall or housing")
};
function lineStateVariables(access) {
  const b = access === "readable" ? readable : manipulatable;
  return {
    pin: b.double("Pa", "Inlet pressure"),
    tin: b.double("K", "Inlet temperature"),
    mfin: b.double("kg/s", "Inlet mass flow"),
    pout: b.double("Pa", "Outlet pressure"),
    tout: b.double("K", "Outlet temperature")
  };
}
var UP_BACKITER_VARIABLES = {
  pUpBackiter: manipulatable.double("Pa", "Pressure demand passed upstream"),
  tUpBackiter: manipulatable.double("K", "Temperature demand passed upstream"),
  mfUpBackiter: manipulatable.double("kg/s", "Mass flow demand passed upstream")
};
var GasLineElement = class extends Model {
  /** Wall-to-gas heat transfer coefficient of the last iteration [W/(m²·K)]. */
  alfa = 0;
  /** Helium properties of the last evaluation, reused to avoid allocation. */
  gas = heliumState();
  /** Copies the inlet state into pin/tin/mfin; returns the fluid. */
  readInlet() {
    const p = this.inputPort;
    this.pin = p.pressure;
    this.tin = p.temperature;
    this.mfin = p.massflow;
    return p.fluid;
  }
  /** Without flow the element passes the inlet state on (at `pout`, normally the inlet pressure). */
  passThrough(fluid, pout) {
    this.pout = pout;
    this.tout = this.tin;
    this.outputPort.setOutput(fluid, this.pout, this.tout, this.mfin);
    return STEP_OK;
  }
  backIterStep() {
    const out = this.outputPort;
    const bad = rejectsBoundaryDemand(out, "port 1", this.name, this.ctx.log);
    this.mfUpBackiter = out.boundaryMassflow;
    this.pUpBackiter = out.boundaryPressure;
    this.tUpBackiter = out.boundaryTemperature;
    demandMassflow(this.inputPort, out.boundaryFluid, this.mfUpBackiter);
    return bad ? STEP_ERROR : STEP_OK;
  }
};
var MIN_FLOW = 1e-6;

// worker/models/rocketpropulsion/hp-bottle-t1.ts
var G_LOAD = 9.81;
var ENTHALPY_REF_BAR = 5;
var PI_BOTTLE = 3.14159;
var INIT_MASSFLOW = 0.01;
function enthalpy(t) {
  return -19846.5 + 5732.967 * t - 2.42982 * Math.pow(t, 2) + 3332099e-9 * Math.pow(t, 3);
}
var HPBottleT1 = class extends defineModel({
  className: "org.opensimkit.models.rocketpropulsion.HPBottleT1",
  solver: { name: "Euler", maxStep: 5, minStep: 1e-3 },
  lists: ["timeStep"],
  summary: "Helium high-pressure vessel (spherical)",
  ports: { outputPort: { type: "PureGasPort", direction: "out", description: "Gas outlet" } },
  variables: {
    mass: manipulatable.double("kg", "Mass of the vessel (wall)"),
    volume: manipulatable.double("m^3", "Inner volume of the vessel"),
    specificHeatCapacity: manipulatable.double("J/(kg*K)", "Specific heat capacity of the wall"),
    ptotal: manipulatable.double("Pa", "Gas pressure", { xmlUnit: "bar" }),
    ttotal: manipulatable.double("K", "Gas temperature"),
    twall: manipulatable.double("K", "Wall temperature (set to ttotal by init)"),
    pgrad: readable.double("Pa/s", "Rate of change of the gas pressure"),
    tgrad: readable.double("K/s", "Rate of change of the gas temperature"),
    twgrad: readable.double("K/s", "Rate of change of the wall temperature"),
    mtotal: readable.double("kg", "Gas mass in the vessel"),
    mftotal: readable.double("kg/s", "Gas mass flow out of the vessel"),
    fluid: manipulatable.string("Gas in the vessel")
  }
}) {
  // Internal state, named as in the Java class.
  diam = 0;
  surface = 0;
  pold = 0;
  told = 0;
  twold = 0;
  /** Wall-to-gas heat flow of the previous step [W]. */
  qHFlow = 0;
  pinit = 0;
  gas = heliumState();
  init() {
    this.ptotal = this.ptotal * 1e5;
    const pi = this.ctx.quirks.truncatedPi ? PI_BOTTLE : Math.PI;
    const radius = Math.pow(this.volume * 3 / (4 * pi), 0.33333);
    this.diam = radius * 2;
    this.surface = 4 * pi * Math.pow(radius, 2);
    this.qHFlow = 0;
    this.pinit = this.ptotal;
    this.twall = this.ttotal;
    this.pgrad = 0;
    this.tgrad = 0;
    this.twgrad = 0;
    this.pold = this.ptotal;
    this.told = this.ttotal;
    this.twold = this.twall;
    this.mtotal = helium(this.ptotal, this.ttotal, this.gas).rho * this.volume;
    this.mftotal = INIT_MASSFLOW;
  }
  massOnBoard() {
    return this.mtotal;
  }
  timeStep(_time, dt) {
    const dm = this.mftotal * dt;
    const pBar = this.ptotal / 1e5;
    const t0 = this.ttotal;
    const jkc = jouleKelvinCoefficient(pBar, t0, this.ctx.log);
    const tRef = t0 + -jkc * (pBar - ENTHALPY_REF_BAR);
    const h = enthalpy(tRef);
    const m = this.mtotal;
    const dT = this.qHFlow * dt / (m * CV_HELIUM) + this.mftotal * t0 * dt / m - h * this.mftotal * dt / (m * CV_HELIUM);
    this.ttotal = t0 + dT;
    this.mtotal = m - dm;
    const rho = this.mtotal / this.volume;
    this.ptotal = this.realGasPressure(rho, this.ttotal);
    const he = helium(this.ptotal, this.ttotal, this.gas);
    const tw = this.twall;
    const t = this.ttotal;
    const prandtl = CP_HELIUM * he.eta / he.lambda;
    const grashof = Math.abs(G_LOAD * Math.pow(this.diam, 3) * (tw - t)) / (Math.pow(he.nue, 2) * ((tw + t) / 2));
    const nusselt = 0.098 * Math.pow(grashof * prandtl, 0.345);
    const alpha = nusselt * he.lambda / this.diam;
    const qNew = alpha * this.surface * (tw - t);
    this.twall = tw - this.qHFlow * dt / (this.mass * this.specificHeatCapacity);
    this.qHFlow = qNew;
    this.pgrad = (this.ptotal - this.pold) / dt;
    this.tgrad = (this.ttotal - this.told) / dt;
    this.twgrad = (this.twall - this.twold) / dt;
    this.pold = this.ptotal;
    this.told = this.ttotal;
    this.twold = this.twall;
    return STEP_OK;
  }
  /**
   * Pressure p with p = Z(p)·ρ·R·T by a stepped search: steps of 1 MPa upwards from 0.7·ρRT,
   * stepping back and dividing the step by 10 whenever the guess overshoots, until the relative
   * residual is at most 1% of epsrel. OSK 3.7 behaviour, kept in both profiles: if the search reaches its upper end
   * (1.1·pinit) it returns the last value computed, converged or not (0 if none).
   */
  realGasPressure(rho, t) {
    const faktor = compressibilityFactor(t);
    const tol = 0.01 * this.ctx.epsrel;
    let lo = 0.7 * rho * R_HELIUM * t;
    let hi = this.pinit * 1.1;
    let step = 1e6;
    let p = 0;
    for (let guess = lo; guess < hi; guess += step) {
      const z = 1 + faktor * guess / 1e5;
      p = z * rho * R_HELIUM * t;
      if (Math.abs((guess - p) / guess) <= tol) break;
      if (guess > p) {
        lo = guess - step;
        hi = guess;
        step = step / 10;
        guess = lo;
      }
    }
    return p;
  }
  iterationStep() {
    this.outputPort.setOutput(this.fluid, this.ptotal, this.ttotal, this.mftotal);
    return STEP_OK;
  }
  backIterStep() {
    this.mftotal = this.outputPort.boundaryMassflow;
    return rejectsBoundaryDemand(this.outputPort, "port 0", this.name, this.ctx.log) ? STEP_ERROR : STEP_OK;
  }
};

// worker/physics/gas-heat-transfer.ts
var RE_MAX = 2e6;
var RE_TURBULENT = 2300;
var RE_NO_HEAT_TRANSFER = 1e3;
var NU_LAMINAR = 3.66;
var NUSSELT_EXPONENT = Math.trunc(2 / 3);
var GNIELINSKI_EXPONENT = 2 / 3;
function gasWallAlpha(re, he, d, l, log, source, quirks) {
  let r = re;
  const pr = CP_HELIUM * he.eta / he.lambda;
  if (r > RE_MAX) {
    log.info("Re number exceeding upper limit", source);
    r = RE_MAX;
  } else if (r < RE_TURBULENT) {
    if (!quirks.laminarNoHeatTransfer) return laminarNusselt(Math.max(r, 0), pr, d, l) * he.lambda / d;
    r = RE_NO_HEAT_TRANSFER;
  }
  const exponent = quirks.nusseltIntegerExponent ? NUSSELT_EXPONENT : GNIELINSKI_EXPONENT;
  const xi = Math.pow(1.82 * Math.log10(r) - 1.64, -2);
  const nu = xi / 8 * (r - 1e3) * pr / (1 + 12.7 * Math.sqrt(xi / 8) * (Math.pow(pr, exponent) - 1)) * (1 + Math.pow(d / l, exponent));
  return nu * he.lambda / d;
}
function laminarNusselt(re, pr, d, l) {
  const gz = re * pr * d / l;
  return NU_LAMINAR + 0.0668 * gz / (1 + 0.04 * Math.pow(gz, 2 / 3));
}
function heatToGas(alphaArea, tWall, tGas, mdot) {
  const c = mdot * CP_HELIUM;
  return c > 0 ? c * (tWall - tGas) * -Math.expm1(-alphaArea / c) : 0;
}

// worker/models/rocketpropulsion/pipe-t1.ts
var SEGMENTS = 10;
var PI_PIPE = 3.1415;
var MAX_ROUGHNESS = 0.05;
function frictionFactor(re, k) {
  if (re < 1) return 0;
  let reBound = 1e3;
  for (let i = 0; i < 6; i++) reBound = Math.pow(16 * Math.log10(2.51 * 0.125 / Math.sqrt(reBound) + k / 3.71), 2);
  if (re <= reBound) return 64 / re;
  let la = 0.0515;
  for (let i = 0; i < 6; i++) la = 0.25 / Math.pow(Math.log10(2.51 / re / Math.sqrt(la) + k / 3.71), 2);
  return la;
}
var PipeT1 = class extends defineModel(
  {
    className: "org.opensimkit.models.rocketpropulsion.PipeT1",
    solver: { name: "Euler", maxStep: 10, minStep: 1e-3 },
    lists: ["timeStep"],
    summary: "Helium pipe with 10 thermal wall segments",
    ports: GAS_LINE_PORTS,
    variables: {
      ...LINE_GEOMETRY_VARIABLES,
      specificMass: manipulatable.double("kg/m", "Wall mass per length"),
      surfaceRoughness: manipulatable.double("m", "Absolute wall roughness (clamped to 0.05 m)"),
      temperatures: manipulatable.array(SEGMENTS, "K", "Wall temperature of each segment"),
      qHFlow: manipulatable.array(SEGMENTS, "W", "Wall-to-gas heat flow of each segment"),
      massPElem: manipulatable.double("kg", "Wall mass of one segment (set by init)"),
      ...lineStateVariables("manipulatable"),
      ...UP_BACKITER_VARIABLES
    }
  },
  GasLineElement
) {
  /** Marching gas temperature; left at the outlet value by the iteration. */
  tstatin = 0;
  init() {
    this.massPElem = this.specificMass * this.length / SEGMENTS;
  }
  timeStep(_time, dt) {
    this.readInlet();
    if (this.mfin <= MIN_FLOW) return STEP_OK;
    const wallHeat = this.specificHeatCapacity;
    for (let j = 0; j < SEGMENTS; j++) {
      const q = this.ctx.quirks.laminarNoHeatTransfer ? this.alfa * (this.ctx.quirks.truncatedPi ? PI_PIPE : Math.PI) * this.innerDiameter * this.length * (this.temperatures[j] - this.tstatin) / 10 : heatToGas(this.alfa * Math.PI * this.innerDiameter * this.length / SEGMENTS, this.temperatures[j], this.tstatin, this.mfin);
      this.qHFlow[j] = q;
      this.tstatin = this.tstatin + q / (this.mfin * CP_HELIUM);
      this.temperatures[j] = this.temperatures[j] - q * dt / (this.massPElem * wallHeat);
    }
    return STEP_OK;
  }
  iterationStep() {
    const fluid = this.readInlet();
    if (this.mfin <= MIN_FLOW) return this.passThrough(fluid, this.pin);
    const d = this.innerDiameter;
    const he = helium(this.pin, this.tin, this.gas);
    const v = 4 * this.mfin / (he.rho * (this.ctx.quirks.truncatedPi ? PI_PIPE : Math.PI) * Math.pow(d, 2));
    const re = v * d / he.nue;
    if (this.surfaceRoughness >= MAX_ROUGHNESS) this.surfaceRoughness = MAX_ROUGHNESS;
    const zeta = frictionFactor(re, this.surfaceRoughness) * this.length / d;
    this.pout = this.pin - he.rho / 2 * Math.pow(v, 2) * zeta;
    this.alfa = gasWallAlpha(re, he, d, this.length, this.ctx.log, this.name, this.ctx.quirks);
    this.tstatin = this.tin;
    for (let j = 0; j < SEGMENTS; j++) {
      const q = this.ctx.quirks.laminarNoHeatTransfer ? this.alfa * Math.PI * d * this.length * (this.temperatures[j] - this.tstatin) / 10 : heatToGas(this.alfa * Math.PI * d * this.length / SEGMENTS, this.temperatures[j], this.tstatin, this.mfin);
      this.qHFlow[j] = q;
      this.tstatin = this.tstatin + q / (this.mfin * CP_HELIUM);
    }
    this.tout = this.tstatin;
    if (this.tout - this.tin > 10) this.ctx.log.info(`Temp. change > 10 deg. in pipe '${this.name}'`, this.name);
    this.outputPort.setOutput(fluid, this.pout, this.tout, this.mfin);
    return STEP_OK;
  }
};

// worker/models/rocketpropulsion/junction-t1.ts
var PRESSURE_TOLERANCE_SCALE = 1e5;
var M = manipulatable;
function inletState(side) {
  const where = `${side.toLowerCase()} inlet`;
  return {
    [`pin${side}`]: M.double("Pa", `Pressure at the ${where}`),
    [`tin${side}`]: M.double("K", `Temperature at the ${where}`),
    [`mfin${side}`]: M.double("kg/s", `Mass flow at the ${where}`)
  };
}
var JunctionT1 = class extends defineModel({
  className: "org.opensimkit.models.rocketpropulsion.JunctionT1",
  solver: { name: "none", maxStep: 1e6, minStep: 1e-6 },
  lists: [],
  summary: "Gas junction: two inlets, one outlet",
  ports: {
    inputPortLeft: { type: "PureGasPort", direction: "in", description: "Left gas inlet" },
    inputPortRight: { type: "PureGasPort", direction: "in", description: "Right gas inlet" },
    outputPort: { type: "PureGasPort", direction: "out", description: "Gas outlet" }
  },
  variables: {
    ...inletState("Left"),
    ...inletState("Right"),
    pout: M.double("Pa", "Outlet pressure (mean of the inlets)"),
    tout: M.double("K", "Outlet temperature (flow-weighted mix)"),
    mfout: M.double("kg/s", "Outlet mass flow")
  }
}) {
  /** Share of the downstream demand asked from the left inlet. */
  splitfactor = 0;
  oldsplitfactor = 0;
  hydrError = 0;
  oldhydrError = 0;
  /** First change of the split factor. */
  stepsize = 0;
  startflag = 0;
  init() {
    this.splitfactor = 0.5;
    this.oldsplitfactor = 0.5;
    this.stepsize = 0.1;
    this.startflag = 0;
  }
  iterationStep() {
    const l = this.inputPortLeft;
    const r = this.inputPortRight;
    this.pinLeft = l.pressure;
    this.tinLeft = l.temperature;
    this.mfinLeft = l.massflow;
    this.pinRight = r.pressure;
    this.tinRight = r.temperature;
    this.mfinRight = r.massflow;
    if (this.mfinLeft === 0 && this.mfinRight === 0) {
      this.emit(l.fluid, 0, (this.pinLeft + this.pinRight) / 2, (this.tinLeft + this.tinRight) / 2);
      return STEP_OK;
    }
    if (this.mfinLeft === 0) {
      this.emit(r.fluid, this.mfinRight, this.pinRight, this.tinRight);
      return STEP_OK;
    }
    if (this.mfinRight === 0) {
      this.emit(l.fluid, this.mfinLeft, this.pinLeft, this.tinLeft);
      return STEP_OK;
    }
    let result = STEP_OK;
    this.hydrError = this.pinLeft - this.pinRight;
    if (Math.abs(this.hydrError) >= PRESSURE_TOLERANCE_SCALE * this.ctx.epsrel) {
      if (this.startflag === 0) {
        this.splitfactor = this.oldsplitfactor + this.stepsize;
        this.oldhydrError = this.hydrError;
        this.startflag = 1;
      } else {
        const next = this.splitfactor + this.hydrError * (this.splitfactor - this.oldsplitfactor) / (this.oldhydrError - this.hydrError);
        this.oldhydrError = this.hydrError;
        this.oldsplitfactor = this.splitfactor;
        this.splitfactor = next;
      }
      result = STEP_AGAIN;
    } else {
      this.startflag = 1;
    }
    const mf = this.mfinLeft + this.mfinRight;
    const t = (this.tinLeft * this.mfinLeft + this.tinRight * this.mfinRight) / mf;
    this.emit(l.fluid, mf, (this.pinLeft + this.pinRight) / 2, t);
    return result;
  }
  emit(fluid, mf, p, t) {
    this.mfout = mf;
    this.pout = p;
    this.tout = t;
    this.outputPort.setOutput(fluid, p, t, mf);
  }
  backIterStep() {
    const out = this.outputPort;
    const bad = rejectsBoundaryDemand(out, "port 2", this.name, this.ctx.log);
    demandMassflow(this.inputPortLeft, out.boundaryFluid, out.boundaryMassflow * this.splitfactor);
    demandMassflow(this.inputPortRight, out.boundaryFluid, out.boundaryMassflow * (1 - this.splitfactor));
    return bad ? STEP_ERROR : STEP_OK;
  }
};

// worker/models/rocketpropulsion/filter-t1.ts
var HOUSING_HEAT_DIVISOR_TIMESTEP = 10;
var FilterT1 = class extends defineModel(
  {
    className: "org.opensimkit.models.rocketpropulsion.FilterT1",
    solver: { name: "none", maxStep: 10, minStep: 1e-3 },
    lists: ["timeStep"],
    summary: "Helium filter with linear pressure loss",
    ports: GAS_LINE_PORTS,
    variables: {
      ...LINE_GEOMETRY_VARIABLES,
      specificMass: manipulatable.double("kg/m", "Housing mass per length"),
      temperature: manipulatable.double("K", "Housing temperature"),
      referencePressureLoss: manipulatable.double("Pa", "Pressure loss at the reference mass flow", { xmlUnit: "bar" }),
      referenceMassFlow: manipulatable.double("kg/s", "Reference mass flow of the linear pressure loss"),
      ...lineStateVariables("readable"),
      ...UP_BACKITER_VARIABLES
    }
  },
  GasLineElement
) {
  qHFlow = 0;
  /** Housing mass [kg]. */
  mass = 0;
  init() {
    this.qHFlow = 0;
    this.mass = this.specificMass * this.length;
    this.referencePressureLoss = this.referencePressureLoss * 1e5;
  }
  /** Housing-to-gas heat flow [W] at gas temperature tGas. */
  housingHeat(tGas) {
    if (!this.ctx.quirks.laminarNoHeatTransfer) return heatToGas(this.alfa * Math.PI * this.innerDiameter * this.length, this.temperature, tGas, this.mfin);
    return this.alfa * Math.PI * this.innerDiameter * this.length * (this.temperature - tGas);
  }
  timeStep(_time, dt) {
    this.readInlet();
    if (this.mfin <= MIN_FLOW) return STEP_OK;
    this.qHFlow = this.housingHeat(this.tin) / HOUSING_HEAT_DIVISOR_TIMESTEP;
    this.temperature = this.temperature - this.qHFlow * dt / (this.mass * this.specificHeatCapacity);
    return STEP_OK;
  }
  iterationStep() {
    const fluid = this.readInlet();
    if (this.mfin <= MIN_FLOW) return this.passThrough(fluid, this.pin);
    const d = this.innerDiameter;
    const dp = this.referencePressureLoss * this.mfin / this.referenceMassFlow;
    const he = helium(this.pin - dp / 2, this.tin, this.gas);
    const v = this.mfin * 4 / (d * d * Math.PI * he.rho);
    this.alfa = gasWallAlpha(v * d / he.nue, he, d, this.length, this.ctx.log, this.name, this.ctx.quirks);
    this.qHFlow = this.housingHeat(this.tin);
    const dT = this.qHFlow / (this.mfin * CP_HELIUM);
    if (dT > 10) this.ctx.log.info(`Temp. change > 10 deg. in filter '${this.name}`, this.name);
    this.pout = this.pin - dp;
    this.tout = this.tin + dT;
    this.outputPort.setOutput(fluid, this.pout, this.tout, this.mfin);
    return STEP_OK;
  }
};

// worker/models/rocketpropulsion/p-reg-t1.ts
var PI_REG = 3.1415;
var PRegT1 = class extends defineModel(
  {
    className: "org.opensimkit.models.rocketpropulsion.PRegT1",
    solver: { name: "Euler", maxStep: 10, minStep: 1e-3 },
    lists: ["timeStep"],
    summary: "Dome pressure regulator (outlet pressure polynomial in bar)",
    ports: GAS_LINE_PORTS,
    variables: {
      ...LINE_GEOMETRY_VARIABLES,
      mass: manipulatable.double("kg", "Housing mass"),
      pcoeff: manipulatable.array(4, "bar", "Outlet pressure as a cubic in the inlet pressure [bar], coefficients c0..c3"),
      temperature: manipulatable.double("K", "Housing temperature"),
      ...lineStateVariables("manipulatable"),
      ...UP_BACKITER_VARIABLES
    }
  },
  GasLineElement
) {
  qHFlow = 0;
  /** Gas temperature after throttling, before the housing heat. */
  tstatin = 0;
  init() {
    this.qHFlow = 0;
  }
  /** Housing-to-gas heat flow [W] at gas temperature tGas. */
  housingHeat(tGas) {
    if (!this.ctx.quirks.laminarNoHeatTransfer) return heatToGas(this.alfa * Math.PI * this.innerDiameter * this.length / 10, this.temperature, tGas, this.mfin);
    return this.alfa * (this.ctx.quirks.truncatedPi ? PI_REG : Math.PI) * this.innerDiameter * this.length * (this.temperature - tGas) / 10;
  }
  timeStep(_time, dt) {
    this.readInlet();
    if (this.mfin <= MIN_FLOW) return STEP_OK;
    this.qHFlow = this.housingHeat(this.tstatin);
    this.tstatin = this.tstatin + this.qHFlow / (this.mfin * CP_HELIUM);
    this.temperature = this.temperature - this.qHFlow * dt / (this.mass * this.specificHeatCapacity);
    return STEP_OK;
  }
  iterationStep() {
    const fluid = this.readInlet();
    const c = this.pcoeff;
    const open = !this.ctx.quirks.regulatorAboveInletPressure;
    if (this.mfin <= MIN_FLOW) {
      return this.passThrough(fluid, open ? Math.min(c[0] * 1e5, this.pin) : c[0] * 1e5);
    }
    const pinBar = this.pin / 1e5;
    const jkc = jouleKelvinCoefficient(pinBar, this.tin, this.ctx.log);
    const setBar = c[0] + c[1] * pinBar + c[2] * Math.pow(pinBar, 2) + c[3] * Math.pow(pinBar, 3);
    const poutBar = open ? Math.min(setBar, pinBar) : setBar;
    this.pout = poutBar * 1e5;
    this.tout = this.tin + -jkc * (pinBar - poutBar);
    this.tstatin = this.tout;
    const d = this.innerDiameter;
    const he = helium(this.pout, this.tout, this.gas);
    const v = this.mfin * 4 / (d * d * Math.PI * he.rho);
    this.alfa = gasWallAlpha(v * d / he.nue, he, d, this.length, this.ctx.log, this.name, this.ctx.quirks);
    this.qHFlow = this.housingHeat(this.tout);
    const dT = this.qHFlow / (this.mfin * CP_HELIUM);
    this.tout = this.tout + dT;
    if (dT > 10) this.ctx.log.info(`Temp. change > 10 deg. in press. regulator '${this.name}'`, this.name);
    this.outputPort.setOutput(fluid, this.pout, this.tout, this.mfin);
    return STEP_OK;
  }
};

// worker/models/rocketpropulsion/split-t1.ts
var SplitT1 = class extends defineModel({
  className: "org.opensimkit.models.rocketpropulsion.SplitT1",
  solver: { name: "none", maxStep: 1e6, minStep: 1e-6 },
  lists: [],
  summary: "Gas split: one inlet, two outlets",
  ports: {
    inputPort: { type: "PureGasPort", direction: "in", description: "Gas inlet" },
    outputPortLeft: { type: "PureGasPort", direction: "out", description: "Left gas outlet" },
    outputPortRight: { type: "PureGasPort", direction: "out", description: "Right gas outlet" }
  },
  variables: {
    ...lineStateVariables("manipulatable"),
    mfoutLeft: manipulatable.double("kg/s", "Mass flow out of the left outlet"),
    mfoutRight: manipulatable.double("kg/s", "Mass flow out of the right outlet"),
    ...UP_BACKITER_VARIABLES
  }
}) {
  /** Downstream demands of the last backward pass [kg/s]. */
  mfboundLeft = 0;
  mfboundRight = 0;
  iterationStep() {
    const p = this.inputPort;
    this.pin = p.pressure;
    this.tin = p.temperature;
    this.mfin = p.massflow;
    this.pout = this.pin;
    this.tout = this.tin;
    if (this.mfin > 0) {
      const demand = this.mfboundLeft + this.mfboundRight;
      if (demand === 0 && !this.ctx.quirks.splitNaNAtZeroDemand) {
        this.mfoutLeft = this.mfin / 2;
        this.mfoutRight = this.mfin / 2;
      } else {
        this.mfoutLeft = this.mfin * (this.mfboundLeft / demand);
        this.mfoutRight = this.mfin * (this.mfboundRight / demand);
      }
    } else {
      this.mfoutLeft = 0;
      this.mfoutRight = 0;
    }
    this.outputPortLeft.setOutput(p.fluid, this.pout, this.tout, this.mfoutLeft);
    this.outputPortRight.setOutput(p.fluid, this.pout, this.tout, this.mfoutRight);
    return STEP_OK;
  }
  backIterStep() {
    const l = this.outputPortLeft;
    const r = this.outputPortRight;
    const badLeft = rejectsBoundaryDemand(l, "left port", this.name, this.ctx.log);
    const badRight = rejectsBoundaryDemand(r, "right port", this.name, this.ctx.log);
    this.mfboundLeft = l.boundaryMassflow;
    this.mfboundRight = r.boundaryMassflow;
    this.mfUpBackiter = this.mfboundLeft + this.mfboundRight;
    this.pUpBackiter = (l.boundaryPressure + r.boundaryPressure) / 2;
    this.tUpBackiter = (l.boundaryTemperature + r.boundaryTemperature) / 2;
    this.inputPort.setBoundary(l.boundaryFluid, this.pUpBackiter, this.tUpBackiter, this.mfUpBackiter);
    return badLeft || badRight ? STEP_ERROR : STEP_OK;
  }
};

// worker/physics/deqsys.ts
var DEQ_OK = 0;
var DEQ_TOLERANCE_TOO_SMALL = 1;
var DEQ_END_BEFORE_START = 2;
var DEQ_STEP_TOO_SMALL = 3;
var DEQ_BAD_DIMENSION = 4;
var DEQ_MAX_CALLS = 5;
var MAX_EQUATIONS = 20;
var EPSILON = Number.EPSILON;
var EPS1 = Math.pow(EPSILON, 0.75);
var EPS2 = 100 * EPSILON;
var ZEROS2 = new Float64Array(MAX_EQUATIONS);
function maxAbsNorm(a, b, n) {
  let max = 0;
  for (let i = 0; i < n; i++) {
    const d = Math.abs(a[i] - b[i]);
    if (d > max) max = d;
  }
  return max;
}
function scaledError(y4, y5, n, epsabs, epsrel) {
  let max = 0;
  for (let i = 0; i < n; i++) {
    const d = Math.abs(y4[i] - y5[i]);
    const tol = epsabs + epsrel * Math.abs(y5[i]);
    const r = tol > 0 ? d / tol : d > 0 ? Infinity : 0;
    if (r > max) max = r;
  }
  return max;
}
function oskNorm(a, b, n) {
  let max = 0;
  for (let i = 0; i < n; i++) {
    const d = a[i] - b[i];
    if (d > max) max = d;
  }
  return max;
}
var DEqSys = class {
  /**
   * @param n number of equations (OSK allows 1..20)
   * @param log where the DEqSys warnings and errors go
   * @param source model name the log lines are attributed to
   * @param oskErrorNorm OSK 3.7's step-size control (`quirks.normIgnoresNegative`): positive
   *   differences only, against one tolerance scaled by the largest positive state value. Else
   *   absolute differences, each component against epsabs + epsrel·|yᵢ|.
   */
  constructor(n, log, source, oskErrorNorm = true) {
    this.n = n;
    this.log = log;
    this.source = source;
    this.oskErrorNorm = oskErrorNorm;
    this.norm = oskErrorNorm ? oskNorm : maxAbsNorm;
  }
  n;
  log;
  source;
  oskErrorNorm;
  k1 = new Float64Array(MAX_EQUATIONS);
  k2 = new Float64Array(MAX_EQUATIONS);
  k3 = new Float64Array(MAX_EQUATIONS);
  k4 = new Float64Array(MAX_EQUATIONS);
  k5 = new Float64Array(MAX_EQUATIONS);
  k6 = new Float64Array(MAX_EQUATIONS);
  yStage = new Float64Array(MAX_EQUATIONS);
  /** 4th- and 5th-order results of the last England step. */
  y4 = new Float64Array(MAX_EQUATIONS);
  y5 = new Float64Array(MAX_EQUATIONS);
  norm;
  /**
   * Integrates y from x to xEnd, starting with step h; y is updated in place. Returns OSK's code:
   * DEQ_OK, or one of the DEQ_* errors (y is unchanged for 1–4; for 5 it holds a partial result).
   * `ifmax` bounds the derivative calls (6 per attempted step); it is only checked after an
   * accepted sub-step that did not reach xEnd.
   */
  integrate(deriv, x, y, xEnd, h, epsabs, epsrel, ifmax) {
    const n = this.n;
    const sign = xEnd >= 0 ? 1 : -1;
    const xStop = (1 - sign * EPS2) * xEnd;
    let calls = 0;
    let last = false;
    const yMax = this.norm(y, ZEROS2, n);
    if (epsabs <= EPS2 * yMax && epsrel <= EPS2) {
      return this.fail(DEQ_TOLERANCE_TOO_SMALL, "Value for abs. and rel. accuracy in DEqSys() below numeric accuracy.");
    } else if (xStop < x) {
      return this.fail(DEQ_END_BEFORE_START, "Integration step end not reached.");
    } else if (h < EPS2 * Math.abs(x)) {
      return this.fail(DEQ_STEP_TOO_SMALL, "Value for integration stepsize in DEqSys() below numeric accuracy.");
    } else if (n <= 0 || n > MAX_EQUATIONS) {
      this.log?.error("Error in DEqSys() : Number of equations exceeds 20. ", this.source);
      this.log?.error("                    Dimension must also to be adapted in ENGL45() ", this.source);
      return DEQ_BAD_DIMENSION;
    }
    if (x + h > xStop) {
      h = xEnd - x;
      last = true;
    }
    for (; ; ) {
      this.englandStep(deriv, x, h, y);
      calls += 6;
      let s;
      if (this.oskErrorNorm) {
        const diff = oskNorm(this.y4, this.y5, n);
        if (diff < EPS2) {
          s = 2;
        } else {
          s = Math.sqrt(h * (epsabs + epsrel * oskNorm(this.y5, ZEROS2, n)) / diff);
          s = Math.sqrt(s);
        }
      } else {
        const ratio = scaledError(this.y4, this.y5, n, epsabs, epsrel);
        s = ratio < EPS2 ? 2 : Math.sqrt(Math.sqrt(h / ratio));
      }
      if (s > 1) {
        for (let i = 0; i < n; i++) y[i] = this.y5[i];
        x = x + h;
        if (last) return DEQ_OK;
        if (calls > ifmax) {
          return this.fail(DEQ_MAX_CALLS, "Max. number of integration function calls exceeded in DEqSys().", true);
        }
        h = 2 < 0.98 * s ? h * 2 : h * 0.98 * s;
        if (x + h >= xStop) {
          h = xEnd - x;
          last = true;
          if (h < EPS1 * Math.abs(xEnd)) return DEQ_OK;
        }
      } else {
        h = 0.5 > 0.98 * s ? h * 0.5 : h * 0.98 * s;
        last = false;
        if (x + h === x) {
          return this.fail(DEQ_STEP_TOO_SMALL, "Value for integration stepsize in DEqSys() below numeric accuracy.");
        }
      }
    }
  }
  /** England's embedded formula (Engl45): y4 and y5 at x + h from y at x. */
  englandStep(deriv, x, h, y) {
    const { k1, k2, k3, k4, k5, k6, yStage: ys, y4, y5 } = this;
    const n = this.n;
    deriv(x, y, k1);
    for (let i = 0; i < n; i++) ys[i] = y[i] + 0.5 * h * k1[i];
    deriv(x + 0.5 * h, ys, k2);
    for (let i = 0; i < n; i++) ys[i] = y[i] + 0.25 * h * (k1[i] + k2[i]);
    deriv(x + 0.5 * h, ys, k3);
    for (let i = 0; i < n; i++) ys[i] = y[i] + h * (-k2[i] + 2 * k3[i]);
    deriv(x + h, ys, k4);
    for (let i = 0; i < n; i++) ys[i] = y[i] + h / 27 * (7 * k1[i] + 10 * k2[i] + k4[i]);
    deriv(x + 2 / 3 * h, ys, k5);
    for (let i = 0; i < n; i++) {
      ys[i] = y[i] + 16e-4 * h * (28 * k1[i] - 125 * k2[i] + 546 * k3[i] + 54 * k4[i] - 378 * k5[i]);
    }
    deriv(x + 0.2 * h, ys, k6);
    for (let i = 0; i < n; i++) {
      y4[i] = y[i] + h / 6 * (k1[i] + 4 * k3[i] + k4[i]);
      y5[i] = y[i] + h / 336 * (14 * k1[i] + 35 * k4[i] + 162 * k5[i] + 125 * k6[i]);
    }
  }
  fail(code, text, error = false) {
    if (error) this.log?.error(text, this.source);
    else this.log?.warn(text, this.source);
    return code;
  }
};

// worker/physics/java-pow.ts
var LN2_A = 0.6931471805601177;
var LN2_B = -17239444525610826e-29;
var LN2_C = -400865610552017e-40;
var INV_LN2 = 1.4426950408889634;
var SQUARINGS = 10;
var TAYLOR_TERMS = 9;
var SPLIT = 134217729;
var MAX_EXP_ARG = 708;
var MIN_X = Math.pow(2, -1e3);
var MAX_X = Math.pow(2, 1e3);
var R = new Float64Array(2);
function twoProd(a, b) {
  const p = a * b;
  let c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  c = SPLIT * b;
  const bh = c - (c - b);
  const bl = b - bh;
  R[0] = p;
  R[1] = ah * bh - p + ah * bl + al * bh + al * bl;
}
function twoSum(a, b) {
  const s = a + b;
  const bb = s - a;
  R[0] = s;
  R[1] = a - (s - bb) + (b - bb);
}
function ddMul(ah, al, bh, bl) {
  twoProd(ah, bh);
  const h = R[0];
  const l = R[1] + (ah * bl + al * bh);
  R[0] = h + l;
  R[1] = l - (R[0] - h);
}
function ddAdd(ah, al, bh, bl) {
  twoSum(ah, bh);
  const h = R[0];
  const l = R[1] + al + bl;
  R[0] = h + l;
  R[1] = l - (R[0] - h);
}
function ddExpSeries(ah, al) {
  const k = Math.round(ah * INV_LN2);
  twoSum(ah - k * LN2_A, -k * LN2_B);
  const r0h = R[0];
  const r0l = R[1] + (al - k * LN2_C);
  const rh0 = r0h + r0l;
  const rl0 = r0l - (rh0 - r0h);
  const scale = Math.pow(2, -SQUARINGS);
  const sh = rh0 * scale;
  const sl = rl0 * scale;
  let th = 1;
  let tl = 0;
  for (let i = TAYLOR_TERMS; i >= 2; i--) {
    ddMul(th, tl, sh, sl);
    const mh = R[0];
    const ml = R[1];
    const qh = mh / i;
    twoProd(qh, i);
    const ql = (mh - R[0] - R[1] + ml) / i;
    ddAdd(1, 0, qh, ql);
    th = R[0];
    tl = R[1];
  }
  ddMul(th, tl, sh, sl);
  let eh = R[0];
  let el = R[1];
  for (let i = 0; i < SQUARINGS; i++) {
    ddMul(eh, el, eh, el);
    ddAdd(2 * eh, 2 * el, R[0], R[1]);
    eh = R[0];
    el = R[1];
  }
  ddAdd(1, 0, eh, el);
  const p = Math.pow(2, k);
  R[0] *= p;
  R[1] *= p;
}
var EXP_TABLE_SIZE = 64;
var LN2_64_A = Math.round(LN2_A / EXP_TABLE_SIZE * 2 ** 37) / 2 ** 37;
var LN2_64_REST = LN2_A / EXP_TABLE_SIZE - LN2_64_A + LN2_B / EXP_TABLE_SIZE;
var LN2_64_B = Math.round(LN2_64_REST * 2 ** 69) / 2 ** 69;
var LN2_64_C = LN2_64_REST - LN2_64_B + LN2_C / EXP_TABLE_SIZE;
var EXP_HI = new Float64Array(EXP_TABLE_SIZE);
var EXP_LO = new Float64Array(EXP_TABLE_SIZE);
for (let j = 0; j < EXP_TABLE_SIZE; j++) {
  ddExpSeries(j * LN2_A / EXP_TABLE_SIZE, j * LN2_B / EXP_TABLE_SIZE + j * LN2_C / EXP_TABLE_SIZE);
  EXP_HI[j] = R[0];
  EXP_LO[j] = R[1];
}
function ddExp(ah, al) {
  const k = Math.round(ah * (EXP_TABLE_SIZE * INV_LN2));
  twoSum(ah - k * LN2_64_A, -k * LN2_64_B);
  const r0 = R[0];
  const r1 = R[1] + (al - k * LN2_64_C);
  const rh = r0 + r1;
  const rl = r1 - (rh - r0);
  twoProd(rh, rh);
  const sqh = R[0] * 0.5;
  const sql = (R[1] + 2 * rh * rl) * 0.5;
  const tail = rh * rh * rh * (1 / 6 + rh * (1 / 24 + rh * (1 / 120 + rh * (1 / 720 + rh * (1 / 5040)))));
  ddAdd(rh, rl, sqh, sql + tail);
  const j = k & EXP_TABLE_SIZE - 1;
  const th = EXP_HI[j];
  const tl = EXP_LO[j];
  ddMul(th, tl, R[0], R[1]);
  ddAdd(th, tl, R[0], R[1]);
  const p = Math.pow(2, (k - j) / EXP_TABLE_SIZE);
  R[0] *= p;
  R[1] *= p;
}
function javaPowInt(x, n) {
  if (n === 0) return 1;
  if (n === 1) return x;
  if (n === 2) return x * x;
  let hi = x;
  let lo = 0;
  for (let k = 1; k < n; k++) {
    twoProd(hi, x);
    const p = R[0];
    const e = R[1] + lo * x;
    hi = p + e;
    lo = e - (hi - p);
  }
  return Number.isFinite(hi) ? hi : Math.pow(x, n);
}
function javaPowSeries(c, x) {
  let s = 0;
  let hi = x;
  let lo = 0;
  for (let i = 0; i < c.length; i++) {
    if (i === 0) s = s + c[0] * 1;
    else if (i === 1) s = s + c[1] * x;
    else {
      twoProd(hi, x);
      const p = R[0];
      const e = R[1] + lo * x;
      hi = p + e;
      lo = e - (hi - p);
      s = s + c[i] * (Number.isFinite(hi) ? hi : Math.pow(x, i));
    }
  }
  return s;
}
function javaPow(x, y) {
  if (y === 2) return x * x;
  if (y === 0 || y === 1 || x === 1 || !(x > 0) || !Number.isFinite(y) || x < MIN_X || x > MAX_X) {
    if (x < 0 && Number.isInteger(y) && Number.isFinite(x)) {
      const r = javaPow(-x, y);
      return Math.abs(y) % 2 === 1 ? -r : r;
    }
    return Math.pow(x, y);
  }
  if (y === 0.5) return Math.sqrt(x);
  const l0 = Math.log(x);
  ddExp(l0, 0);
  const d = (x - R[0] - R[1]) / R[0];
  const lh = l0 + (d - 0.5 * d * d);
  const ll = d - 0.5 * d * d - (lh - l0);
  twoProd(y, lh);
  const ph = R[0] + (R[1] + y * ll);
  const pl = R[1] + y * ll - (ph - R[0]);
  if (!(Math.abs(ph) <= MAX_EXP_ARG)) return Math.pow(x, y);
  ddExp(ph, pl);
  return R[0] + R[1];
}

// worker/models/rocketpropulsion/tank-t1.ts
var R_OX_VAPOUR = 90.372;
var M_HELIUM = 4003e-6;
var M_OXIDIZER = 0.092011;
var SQRT_M_HELIUM = Math.sqrt(M_HELIUM);
var SQRT_M_OXIDIZER = Math.sqrt(M_OXIDIZER);
var RHO_OX_D = -1.979;
var RHO_OX_E = -4826e-7;
var RHO_FU_D = -0.93949;
var G_LOAD2 = 9.81;
var MMHG_TO_PA = 133.332;
var N_STATES = 20;
var N_COEFF = 8;
var OX = { heMass: 0, gasT: 1, gasV: 2, p: 3, liqT: 4, outerGasT: 5, outerLiqT: 6, sepGasT: 7, sepLiqT: 8, liqMass: 18 };
var FU = { p: 9, heMass: 10, gasT: 11, liqT: 12, gasV: 13, outerGasT: 14, outerLiqT: 15, sepGasT: 16, sepLiqT: 17, liqMass: 19 };
function slotList(slots) {
  return Object.entries(slots).map(([name, index]) => `${name} ${index}`).join(", ");
}
var CompartmentTerms = class {
  rhoLiq = 0;
  vLiq = 0;
  /** Liquid-wetted and gas-wetted outer / separation wall areas and the free surface [m²]. */
  outerLiqArea = 0;
  sepLiqArea = 0;
  freeSurface = 0;
  outerGasArea = 0;
  sepGasArea = 0;
  cpLiq = 0;
  /** Heat flows [W] into the fluids: outer/separation wall → gas or liquid, liquid → gas. */
  qOuterGas = 0;
  qOuterLiq = 0;
  qSepGas = 0;
  qSepLiq = 0;
  qLiqGas = 0;
  /** Wall masses in liquid contact [kg], and the gas-side wall mass rates [kg/s]. */
  mOuterLiq = 0;
  mSepLiq = 0;
  mdotOuterGas = 0;
  mdotSepGas = 0;
  /** Gas constant of the gas phase [J/(kg·K)] and its total heat capacity m·cv [J/K] (oxidizer side only). */
  rGas = 0;
  cvGasTotal = 0;
};
function wettedAreas(t, level, outer, sep, free, outerTotal, sepTotal) {
  t.outerLiqArea = powerSeries(outer, level);
  t.sepLiqArea = powerSeries(sep, level);
  t.freeSurface = powerSeries(free, level);
  t.outerGasArea = outerTotal - t.outerLiqArea;
  t.sepGasArea = sepTotal - t.sepLiqArea;
}
function heatFlows(t, y, s, len, nueGas, prGas, lamGas, nueLiq, prLiq, lamLiq) {
  const tGas = y[s.gasT];
  const tLiq = y[s.liqT];
  t.qOuterGas = convection(t.outerGasArea, len, y[s.outerGasT], tGas, nueGas, prGas, lamGas, NU_WALL_C, NU_WALL_EXP);
  t.qOuterLiq = convection(t.outerLiqArea, len, y[s.outerLiqT], tLiq, nueLiq, prLiq, lamLiq, NU_WALL_C, NU_WALL_EXP);
  t.qSepGas = convection(t.sepGasArea, len, y[s.sepGasT], tGas, nueGas, prGas, lamGas, NU_WALL_C, NU_WALL_EXP);
  t.qSepLiq = convection(t.sepLiqArea, len, y[s.sepLiqT], tLiq, nueLiq, prLiq, lamLiq, NU_WALL_C, NU_WALL_EXP);
  t.qLiqGas = convection(t.freeSurface, len, tLiq, tGas, nueGas, prGas, lamGas, NU_LG_C, NU_LG_EXP);
}
function wallRates(t, y, f, s, cw, mOuterGas, mSepGas, guardOuter) {
  f[s.outerGasT] = gasWallRate(t.qOuterGas, cw, y[s.outerLiqT], y[s.outerGasT], t.mdotOuterGas, mOuterGas);
  f[s.outerLiqT] = liquidWallRate(t.qOuterLiq, t.mOuterLiq, cw, guardOuter);
  f[s.sepGasT] = gasWallRate(t.qSepGas, cw, y[s.sepLiqT], y[s.sepGasT], t.mdotSepGas, mSepGas);
  f[s.sepLiqT] = liquidWallRate(t.qSepLiq, t.mSepLiq, cw, !guardOuter);
}
function liquidWallRate(q, m, cw, guarded) {
  return guarded && !(m > 0) ? 0 : -q / (m * cw);
}
var heatIntoLiquid = (t) => t.qOuterLiq + t.qSepLiq - t.qLiqGas;
var heatIntoGas = (t) => t.qOuterGas + t.qSepGas + t.qLiqGas;
var OSK_IFMAX = 4;
var IFMAX = 600;
var INITIAL_ZEITA = -0.5;
var SUPPLY_CLOSED_FRACTION = 0.01;
var SUPPLY_PRESSURE_MARGIN = 0.01;
var RESIDUAL_FRACTION = 1e-3;
function oxVapourCoefficients(t) {
  if (t < 233) return [-2881.007, 13.4];
  if (t < 263) return [-2373.331, 11.214];
  return [-1741.348, 8.814];
}
function oxLiquidDensity(t) {
  return 2066 + RHO_OX_D * t + RHO_OX_E * javaPowInt(t, 2);
}
function fuLiquidDensity(t) {
  return 1150.34 + RHO_FU_D * t;
}
var powerSeries = javaPowSeries;
var NU_WALL_C = 0.098;
var NU_WALL_EXP = 0.345;
var NU_LG_C = 0.14;
var NU_LG_EXP = 0.333;
function convection(area, len, tw, t, nue, pr, lambda, c, exp) {
  let gr = G_LOAD2 * javaPowInt(len, 3) * (tw - t);
  gr = gr / (javaPowInt(nue, 2) * (tw + t) / 2);
  gr = Math.abs(gr);
  const nu = c * Math.pow(gr * pr, exp);
  const alpha = nu * lambda / len;
  return area * alpha * (tw - t);
}
function gasWallRate(q, cw, tWallLiq, tWallGas, mdot, m) {
  return (-q + cw * (tWallLiq - tWallGas) * mdot) / (m * cw);
}
function pressurantDemand(previousMass, mass, dt) {
  return Math.abs(previousMass - mass) / dt;
}
function flowConverged(inflow, demand) {
  return !(Math.abs((inflow - demand) / demand) > 0.02);
}
var M2 = manipulatable;
var TankT1 = class extends defineModel({
  className: "org.opensimkit.models.rocketpropulsion.TankT1",
  solver: { name: "RKF-4/5", maxStep: 5, minStep: 1e-3 },
  lists: ["timeStep"],
  summary: "Fuel/oxidizer tank with separation wall, 20-state DEQ system",
  ports: {
    inputPortFuelPressureGas: { type: "PureGasPort", direction: "in", description: "Pressurant gas into the fuel compartment" },
    inputPortOxidizerPressureGas: { type: "PureGasPort", direction: "in", description: "Pressurant gas into the oxidizer compartment" },
    outputPortFuel: { type: "PureLiquidPort", direction: "out", description: "Liquid fuel outlet" },
    outputPortOxidizer: { type: "PureLiquidPort", direction: "out", description: "Liquid oxidizer outlet" }
  },
  variables: {
    fuel: M2.string("Fuel name, passed to the fuel outlet"),
    oxidizer: M2.string("Oxidizer name, passed to the oxidizer outlet"),
    fuPressGas: M2.string("Pressurant gas of the fuel compartment"),
    oxPressGas: M2.string("Pressurant gas of the oxidizer compartment"),
    pinFPG: M2.double("Pa", "Fuel-side pressurant inlet pressure"),
    tinFPG: M2.double("K", "Fuel-side pressurant inlet temperature"),
    mfinFPG: M2.double("kg/s", "Fuel-side pressurant inflow"),
    pinOPG: M2.double("Pa", "Oxidizer-side pressurant inlet pressure"),
    tinOPG: M2.double("K", "Oxidizer-side pressurant inlet temperature"),
    mfinOPG: M2.double("kg/s", "Oxidizer-side pressurant inflow"),
    poutFuel: M2.double("Pa", "Fuel outlet pressure"),
    toutFuel: M2.double("K", "Fuel outlet temperature"),
    mfoutFuel: M2.double("kg/s", "Fuel outflow"),
    poutOxidizer: M2.double("Pa", "Oxidizer outlet pressure"),
    toutOxidizer: M2.double("K", "Oxidizer outlet temperature"),
    mfoutOxidizer: M2.double("kg/s", "Oxidizer outflow"),
    VTBR: M2.double("m^3", "Volume of the fuel compartment"),
    VTOX: M2.double("m^3", "Volume of the oxidizer compartment"),
    FAWO: M2.double("m^2", "Outer wall area of the oxidizer compartment"),
    FTWO: M2.double("m^2", "Separation wall area on the oxidizer side"),
    FAWB: M2.double("m^2", "Outer wall area of the fuel compartment"),
    FTWB: M2.double("m^2", "Separation wall area on the fuel side"),
    HGOX: M2.double("m", "Oxidizer fill level where the surface polynomials switch to the *2 set"),
    HGBR: M2.double("m", "Fuel fill level where the surface polynomials switch to the *2 set"),
    CHARMO: M2.double("m", "Characteristic length (diameter) of the oxidizer compartment"),
    CHARMB: M2.double("m", "Characteristic length (diameter) of the fuel compartment"),
    FMAWO: M2.double("kg/m^2", "Area-specific mass of the oxidizer outer wall"),
    FMTW: M2.double("kg/m^2", "Area-specific mass of the separation wall"),
    FMAWB: M2.double("kg/m^2", "Area-specific mass of the fuel outer wall"),
    SPWKO: M2.double("J/(kg*K)", "Specific heat capacity of the oxidizer-side walls"),
    SPWKB: M2.double("J/(kg*K)", "Specific heat capacity of the fuel-side walls"),
    PTO: M2.double("Pa", "Nominal oxidizer compartment pressure", { xmlUnit: "bar" }),
    PENDOX: M2.double("Pa", "Oxidizer pressure at blowdown end (unused)", { xmlUnit: "bar" }),
    PTB: M2.double("Pa", "Nominal fuel compartment pressure", { xmlUnit: "bar" }),
    PENDBR: M2.double("Pa", "Fuel pressure at blowdown end (unused)", { xmlUnit: "bar" }),
    VANFOX: M2.double("m^3", "Initial liquid oxidizer volume"),
    TANFOX: M2.double("K", "Initial oxidizer temperature"),
    VANFBR: M2.double("m^3", "Initial liquid fuel volume"),
    TANFBR: M2.double("K", "Initial fuel temperature"),
    fuLevel: M2.array(N_COEFF, "m", "Fuel fill level vs liquid volume [m^3], polynomial coefficients"),
    fuCOutWSfc: M2.array(N_COEFF, "m^2", "Fuel-wetted outer wall area vs level, above HGBR"),
    fuCSepWSfc: M2.array(N_COEFF, "m^2", "Fuel-wetted separation wall area vs level, above HGBR"),
    fuSfc: M2.array(N_COEFF, "m^2", "Free liquid fuel surface vs level, above HGBR"),
    fuCOutWSfc2: M2.array(N_COEFF, "m^2", "Fuel-wetted outer wall area vs level, at or below HGBR"),
    fuCSepWSfc2: M2.array(N_COEFF, "m^2", "Fuel-wetted separation wall area vs level, at or below HGBR"),
    fuSfc2: M2.array(N_COEFF, "m^2", "Free liquid fuel surface vs level, at or below HGBR"),
    oxLevel: M2.array(N_COEFF, "m", "Oxidizer fill level vs liquid volume [m^3], polynomial coefficients"),
    oxCOutWSfc: M2.array(N_COEFF, "m^2", "Oxidizer-wetted outer wall area vs level, above HGOX"),
    oxCSepWSfc: M2.array(N_COEFF, "m^2", "Oxidizer-wetted separation wall area vs level, above HGOX"),
    oxSfc: M2.array(N_COEFF, "m^2", "Free liquid oxidizer surface vs level, above HGOX"),
    oxCOutWSfc2: M2.array(N_COEFF, "m^2", "Oxidizer-wetted outer wall area vs level, at or below HGOX"),
    oxCSepWSfc2: M2.array(N_COEFF, "m^2", "Oxidizer-wetted separation wall area vs level, at or below HGOX"),
    oxSfc2: M2.array(N_COEFF, "m^2", "Free liquid oxidizer surface vs level, at or below HGOX"),
    YK: M2.array(N_STATES, "", `DEQ state vector (kg, K, m^3, Pa), oxidizer ${slotList(OX)}; fuel ${slotList(FU)}`),
    poxt: readable.double("bar", "Oxidizer compartment pressure"),
    tGOxT: readable.double("K", "Oxidizer-side gas temperature"),
    tLOxT: readable.double("K", "Liquid oxidizer temperature"),
    PFuT: readable.double("bar", "Fuel compartment pressure"),
    tGFuT: readable.double("K", "Fuel-side gas temperature"),
    tLFuT: readable.double("K", "Liquid fuel temperature")
  }
}) {
  // Internal state, named as in OSK (and in the reference traces).
  mfBoundFuelPress = 0;
  mfBoundOxPress = 0;
  pBoundFuelPress = 0;
  pBoundOxPress = 0;
  mfBoundFuel = 0;
  mfBoundOx = 0;
  /** Oxidizer vapour pressure at init [Pa] and its coefficients. */
  PVO = 0;
  AO = 0;
  BO = 0;
  /** Pressurant inlet temperatures. */
  THEINO = 0;
  THEINB = 0;
  /** Gas-side wall masses as left by the last derivative call, and at the previous time step. */
  MAWGO = 0;
  MTWGO = 0;
  MAWGB = 0;
  MTWGB = 0;
  MAWGOA = 0;
  MTWGOA = 0;
  MAWGBA = 0;
  MTWGBA = 0;
  /** Pressurant demand [kg/s]. */
  MPHEOX = 0;
  MPHEBR = 0;
  /** Time of the previous time step [s]. */
  ZEITA = 0;
  /** Initial liquid masses. */
  MLOX = 0;
  MLBR = 0;
  /** Liquid outflows at the last time step (kept for inspection only, as in OSK). */
  MPKTLO = 0;
  MPKTLB = 0;
  /** Oxidizer vapour mass in the gas phase, constant after init (manual eq. 11.22). */
  MDO = 0;
  /** Helium masses at the previous time step. */
  MHEOXA = 0;
  MHEBRA = 0;
  IFMAX = 0;
  /** Passed by value to DEqSys in OSK 3.7, so they stay 0 (kept: diagnostics only). */
  IFANZ = 0;
  IFEHL = 0;
  /**
   * Blowdown flag (manual §11.8.4): 1 while either compartment runs as a closed gas volume.
   * OSK 3.7 never sets it (`quirks.tankBlowdownNeverEnabled`; PENDOX/PENDBR are unused).
   */
  BDFLAG = 0;
  /** Per compartment: the pressurant supply is closed, so the gas expands on its own. */
  blowdownOx = false;
  blowdownFu = false;
  /** False until the first time step has set the previous wall masses (see INITIAL_ZEITA). */
  wallMassesKnown = true;
  integrator = new DEqSys(N_STATES, this.ctx.log, this.name, this.ctx.quirks.normIgnoresNegative);
  derivatives = (x, y, f) => this.deqDeriv(x, y, f);
  heOx = heliumState();
  heFu = heliumState();
  oxTerms = new CompartmentTerms();
  fuTerms = new CompartmentTerms();
  init() {
    const y = this.YK;
    this.PTB = this.PTB * 1e5;
    this.PENDBR = this.PENDBR * 1e5;
    this.PTO = this.PTO * 1e5;
    this.PENDOX = this.PENDOX * 1e5;
    y[OX.p] = this.PTO;
    y[FU.p] = this.PTB;
    this.pBoundFuelPress = this.PTB;
    this.pBoundOxPress = this.PTO;
    this.BDFLAG = 0;
    this.blowdownOx = false;
    this.blowdownFu = false;
    const tox = this.TANFOX;
    const tfu = this.TANFBR;
    this.MLOX = this.VANFOX * oxLiquidDensity(tox);
    this.MLBR = this.VANFBR * fuLiquidDensity(tfu);
    y[OX.liqMass] = this.MLOX;
    y[FU.liqMass] = this.MLBR;
    y[OX.gasV] = this.VTOX - this.VANFOX;
    for (const slot of [OX.liqT, OX.outerGasT, OX.outerLiqT, OX.sepGasT, OX.sepLiqT, OX.gasT]) y[slot] = tox;
    [this.AO, this.BO] = oxVapourCoefficients(tox);
    this.PVO = Math.pow(10, this.AO / tox + this.BO) * MMHG_TO_PA;
    this.MDO = this.PVO * y[OX.gasV] / (tox * R_OX_VAPOUR);
    y[OX.heMass] = (y[OX.p] - this.PVO) * y[OX.gasV] / (tox * R_HELIUM);
    this.MHEOXA = y[OX.heMass];
    y[FU.gasV] = this.VTBR - this.VANFBR;
    y[FU.heMass] = y[FU.p] * y[FU.gasV] / (R_HELIUM * tfu);
    this.MHEBRA = y[FU.heMass];
    for (const slot of [FU.gasT, FU.liqT, FU.outerGasT, FU.outerLiqT, FU.sepGasT, FU.sepLiqT]) y[slot] = tfu;
    this.MPHEOX = 0;
    this.MPHEBR = 0;
    this.mfBoundFuelPress = 0;
    this.mfBoundOxPress = 0;
    this.IFMAX = this.ctx.quirks.tankIntegratorFourCalls ? OSK_IFMAX : IFMAX;
    this.ZEITA = INITIAL_ZEITA;
    this.wallMassesKnown = this.ctx.quirks.tankFirstWallRateFromZero;
  }
  /** Helium in both gas spaces, both liquids and the oxidizer vapour. */
  massOnBoard() {
    const y = this.YK;
    return y[OX.heMass] + y[FU.heMass] + y[OX.liqMass] + y[FU.liqMass] + this.MDO;
  }
  timeStep(time, dt) {
    const y = this.YK;
    this.MPKTLB = this.mfBoundFuel;
    this.MPKTLO = this.mfBoundOx;
    if (!this.ctx.quirks.tankBlowdownNeverEnabled) this.updateBlowdown();
    if (!this.blowdownFu) y[FU.p] = this.inputPortFuelPressureGas.pressure;
    if (!this.blowdownOx) y[OX.p] = this.inputPortOxidizerPressureGas.pressure;
    this.THEINB = this.inputPortFuelPressureGas.temperature;
    this.THEINO = this.inputPortOxidizerPressureGas.temperature;
    const code = this.integrator.integrate(
      this.derivatives,
      time,
      y,
      time + dt,
      dt,
      this.ctx.epsabs,
      this.ctx.epsrel,
      this.IFMAX
    );
    const failed = code === DEQ_TOLERANCE_TOO_SMALL;
    if (failed) this.ctx.log.info(`Error in timestep integration of component '${this.name}'`, this.name);
    this.ZEITA = time;
    this.wallMassesKnown = true;
    this.MAWGOA = this.MAWGO;
    this.MTWGOA = this.MTWGO;
    this.MAWGBA = this.MAWGB;
    this.MTWGBA = this.MTWGB;
    this.MPHEBR = pressurantDemand(this.MHEBRA, y[FU.heMass], dt);
    this.MPHEOX = pressurantDemand(this.MHEOXA, y[OX.heMass], dt);
    this.MHEBRA = y[FU.heMass];
    this.MHEOXA = y[OX.heMass];
    this.mfBoundFuelPress = this.MPHEBR;
    this.mfBoundOxPress = this.MPHEOX;
    this.pBoundFuelPress = y[FU.p];
    this.pBoundOxPress = y[OX.p];
    return failed ? STEP_ERROR : STEP_OK;
  }
  /**
   * A compartment enters blowdown when its supply closes: the supply pressure is clearly below
   * the gas pressure (gas cannot flow back), or the tank asked for pressurant and (almost)
   * nothing arrived (a closed valve, an exhausted bottle). As in the manual (§11.8.4: the stage
   * then runs until the tank pressure has fallen to the minimum for engine feed) it is the last
   * phase: the compartment stays in blowdown, so no step books helium that never flowed.
   */
  updateBlowdown() {
    const y = this.YK;
    const closed = (p, gasPressure, demand) => p.pressure < (1 - SUPPLY_PRESSURE_MARGIN) * gasPressure || demand > 0 && p.massflow <= SUPPLY_CLOSED_FRACTION * demand;
    this.blowdownOx ||= closed(this.inputPortOxidizerPressureGas, y[OX.p], this.mfBoundOxPress);
    this.blowdownFu ||= closed(this.inputPortFuelPressureGas, y[FU.p], this.mfBoundFuelPress);
    this.BDFLAG = this.blowdownOx || this.blowdownFu ? 1 : 0;
  }
  iterationStep() {
    const fuIn = this.inputPortFuelPressureGas;
    const oxIn = this.inputPortOxidizerPressureGas;
    const y = this.YK;
    this.pinFPG = fuIn.pressure;
    this.tinFPG = fuIn.temperature;
    this.mfinFPG = fuIn.massflow;
    this.pinOPG = oxIn.pressure;
    this.tinOPG = oxIn.temperature;
    this.mfinOPG = oxIn.massflow;
    const converged = flowConverged(this.mfinFPG, this.mfBoundFuelPress) && flowConverged(this.mfinOPG, this.mfBoundOxPress);
    this.mfoutFuel = this.mfBoundFuel;
    this.poutFuel = y[FU.p];
    this.toutFuel = y[FU.liqT];
    this.outputPortFuel.setOutput(this.fuel, this.poutFuel, this.toutFuel, this.mfoutFuel);
    this.mfoutOxidizer = this.mfBoundOx;
    this.poutOxidizer = y[OX.p];
    this.toutOxidizer = y[OX.liqT];
    this.outputPortOxidizer.setOutput(this.oxidizer, this.poutOxidizer, this.toutOxidizer, this.mfoutOxidizer);
    this.poxt = y[OX.p] / 1e5;
    this.tGOxT = y[OX.gasT];
    this.tLOxT = y[OX.liqT];
    this.PFuT = y[FU.p] / 1e5;
    this.tGFuT = y[FU.gasT];
    this.tLFuT = y[FU.liqT];
    return converged ? STEP_OK : STEP_AGAIN;
  }
  backIterStep() {
    const fuOk = this.acceptsOutletRequest(this.outputPortFuel, "fuel");
    const oxOk = this.acceptsOutletRequest(this.outputPortOxidizer, "oxidizer");
    this.mfBoundFuel = this.deliverable(this.outputPortFuel.boundaryMassflow, this.YK[FU.liqMass], this.MLBR, "fuel");
    this.mfBoundOx = this.deliverable(this.outputPortOxidizer.boundaryMassflow, this.YK[OX.liqMass], this.MLOX, "oxidizer");
    this.inputPortFuelPressureGas.setBoundary(this.fuPressGas, NO_BOUNDARY, NO_BOUNDARY, this.mfBoundFuelPress);
    this.inputPortOxidizerPressureGas.setBoundary(this.oxPressGas, NO_BOUNDARY, NO_BOUNDARY, this.mfBoundOxPress);
    return fuOk && oxOk ? STEP_OK : STEP_ERROR;
  }
  /**
   * The outflow the tank can give for a demand: under `corrected` (`quirks.tankDeliversWhenEmpty`
   * off) no more than the liquid above the unusable residual (RESIDUAL_FRACTION of the load) within
   * one step; once it is reached the outlet runs dry and the engine stops for want of propellant.
   */
  deliverable(demand, liquid, load, label) {
    if (this.ctx.quirks.tankDeliversWhenEmpty) return demand;
    const available = Math.max(0, liquid - RESIDUAL_FRACTION * load) / (this.ctx.time.stepSize / 1e3);
    if (demand <= available) return demand;
    this.ctx.log.warnOnce(`Tank: ${label} exhausted down to the unusable residual; the outlet runs dry`, this.name);
    return available;
  }
  /** A liquid outlet can only take a mass-flow demand, not a pressure or temperature one. */
  acceptsOutletRequest(p, label) {
    let ok = true;
    if (p.boundaryPressure >= 0) {
      this.ctx.log.info(`Error! Comp. '${this.name}': Pressure request on output port ${label} cannot be handled!`, this.name);
      ok = false;
    }
    if (p.boundaryTemperature >= 0) {
      this.ctx.log.info(`Error! Comp. '${this.name}': Temp. request on output port ${label} cannot be handled!`, this.name);
      ok = false;
    }
    return ok;
  }
  /** The derivative vector F(X, Y) of the tank DEQ system (pressurized mode). */
  deqDeriv(x, y, f) {
    const ox = this.oxTerms;
    const fu = this.fuTerms;
    f[OX.liqMass] = -1 * this.mfBoundOx;
    f[FU.liqMass] = -1 * this.mfBoundFuel;
    this.oxidizerGeometry(ox, y);
    this.fuelGeometry(fu, y);
    this.oxidizerHeatFlows(ox, y);
    this.fuelHeatFlows(fu, y);
    this.wallMasses(x, ox, fu);
    this.oxidizerRates(ox, y, f);
    this.fuelRates(fu, y, f);
  }
  /** Liquid density and volume, and the wetted areas at the level they give. */
  oxidizerGeometry(t, y) {
    t.rhoLiq = oxLiquidDensity(y[OX.liqT]);
    t.vLiq = y[OX.liqMass] / t.rhoLiq;
    const level = powerSeries(this.oxLevel, t.vLiq);
    if (level > this.HGOX) wettedAreas(t, level, this.oxCOutWSfc, this.oxCSepWSfc, this.oxSfc, this.FAWO, this.FTWO);
    else wettedAreas(t, level, this.oxCOutWSfc2, this.oxCSepWSfc2, this.oxSfc2, this.FAWO, this.FTWO);
  }
  fuelGeometry(t, y) {
    t.rhoLiq = fuLiquidDensity(y[FU.liqT]);
    t.vLiq = y[FU.liqMass] / t.rhoLiq;
    const level = powerSeries(this.fuLevel, t.vLiq);
    if (level > this.HGBR) wettedAreas(t, level, this.fuCOutWSfc, this.fuCSepWSfc, this.fuSfc, this.FAWB, this.FTWB);
    else wettedAreas(t, level, this.fuCOutWSfc2, this.fuCSepWSfc2, this.fuSfc2, this.FAWB, this.FTWB);
  }
  /** Oxidizer side: properties of the gas (helium + N2O4 vapour) and of the liquid, then the heat flows. */
  oxidizerHeatFlows(t, y) {
    const mHe = y[OX.heMass];
    const tGas = y[OX.gasT];
    const tLiq = y[OX.liqT];
    const p = y[OX.p];
    const mdo = this.MDO;
    t.rGas = (mHe * R_HELIUM + mdo * R_OX_VAPOUR) / (mHe + mdo);
    const rhoGas = p / (t.rGas * tGas);
    const pVapour = mdo * R_OX_VAPOUR * tGas / y[OX.gasV];
    const pHe = p - pVapour;
    const molHe = mHe / M_HELIUM;
    const molOx = mdo / M_OXIDIZER;
    const molSum = molHe + molOx;
    const xHe = molHe / molSum;
    const xOx = molOx / molSum;
    const etaVapour = (-1.241265 + 857137e-8 * tGas) * 1e-5;
    let etaLiq = 7533e-6 - 6167e-8 * tLiq + 2055e-10 * javaPowInt(tLiq, 2);
    etaLiq = etaLiq - 3234e-13 * javaPowInt(tLiq, 3) + 1966e-16 * javaPowInt(tLiq, 4);
    const he = helium(pHe, tGas, this.heOx);
    let etaGas = he.eta * xHe * SQRT_M_HELIUM;
    etaGas = etaGas + etaVapour * xOx * SQRT_M_OXIDIZER;
    etaGas = etaGas / (xHe * SQRT_M_HELIUM + xOx * SQRT_M_OXIDIZER);
    const lamLiq = -0.13791 + 23304e-7 * tLiq - 47897e-10 * javaPowInt(tLiq, 2);
    const lamVapour = 0.08223 - 2026e-7 * tGas;
    const lamGas = lamVapour * xOx + he.lambda * xHe;
    let cpLiq = -17823.2 + 193.12 * tLiq - 0.65038 * javaPowInt(tLiq, 2);
    cpLiq = cpLiq + 74106e-8 * javaPowInt(tLiq, 3);
    t.cpLiq = cpLiq;
    const cpVapour = 361.7617 + 2.035667 * tGas - 1248147e-9 * javaPowInt(tGas, 2);
    t.cvGasTotal = mdo * (cpVapour - R_OX_VAPOUR) + mHe * CV_HELIUM;
    const cpGas = (CP_HELIUM * mHe + cpVapour * mdo) / (mHe + mdo);
    const prGas = cpGas * etaGas / lamGas;
    const prLiq = cpLiq * etaLiq / lamLiq;
    heatFlows(t, y, OX, this.CHARMO, etaGas / rhoGas, prGas, lamGas, etaLiq / t.rhoLiq, prLiq, lamLiq);
  }
  /** Fuel side: properties of the helium and of the liquid, then the heat flows. */
  fuelHeatFlows(t, y) {
    const tLiq = y[FU.liqT];
    const he = helium(y[FU.p], y[FU.gasT], this.heFu);
    const lamLiq = 0.14246 + 9211e-7 * tLiq - 19029e-10 * javaPowInt(tLiq, 2);
    let etaLiq = 36.77076 - 0.385516 * tLiq + 1263832e-9 * javaPowInt(tLiq, 2);
    etaLiq = etaLiq - 140667e-11 * javaPowInt(tLiq, 3);
    etaLiq = Math.pow(10, etaLiq);
    t.cpLiq = 2733.1 - 0.072365 * tLiq + 24762e-7 * javaPowInt(tLiq, 2);
    const prGas = CP_HELIUM * he.eta / he.lambda;
    const prLiq = t.cpLiq * etaLiq / lamLiq;
    heatFlows(t, y, FU, this.CHARMB, he.nue, prGas, he.lambda, etaLiq / t.rhoLiq, prLiq, lamLiq);
  }
  /**
   * Wall masses (the separation wall split in two halves, one per compartment) and the rates of
   * the gas-side ones since the previous time step.
   */
  wallMasses(x, ox, fu) {
    this.MAWGO = this.FMAWO * ox.outerGasArea;
    ox.mOuterLiq = this.FMAWO * ox.outerLiqArea;
    this.MTWGO = this.FMTW * ox.sepGasArea / 2;
    ox.mSepLiq = this.FMTW * ox.sepLiqArea / 2;
    this.MAWGB = this.FMAWB * fu.outerGasArea;
    fu.mOuterLiq = this.FMAWB * fu.outerLiqArea;
    this.MTWGB = this.FMTW * fu.sepGasArea / 2;
    fu.mSepLiq = this.FMTW * fu.sepLiqArea / 2;
    if (x === 0 || !this.wallMassesKnown) {
      this.MAWGOA = this.MAWGO;
      this.MTWGOA = this.MTWGO;
      this.MAWGBA = this.MAWGB;
      this.MTWGBA = this.MTWGB;
    }
    const dtPrev = x - this.ZEITA;
    ox.mdotOuterGas = (this.MAWGO - this.MAWGOA) / dtPrev;
    ox.mdotSepGas = (this.MTWGO - this.MTWGOA) / dtPrev;
    fu.mdotOuterGas = (this.MAWGB - this.MAWGBA) / dtPrev;
    fu.mdotSepGas = (this.MTWGB - this.MTWGBA) / dtPrev;
  }
  /** Oxidizer rates: liquid temperature, gas volume, helium mass and gas temperature, walls. */
  oxidizerRates(t, y, f) {
    const mHe = y[OX.heMass];
    const tGas = y[OX.gasT];
    const p = y[OX.p];
    const mdo = this.MDO;
    const ko = t.cvGasTotal;
    const hIn = CP_HELIUM * this.THEINO;
    const vOut = -1 * f[OX.liqMass] / t.rhoLiq;
    const sumGas = heatIntoGas(t);
    const lO = hIn - tGas * CV_HELIUM + ko * p * y[OX.gasV] * R_HELIUM / javaPowInt(t.rGas * (mHe + mdo), 2);
    f[OX.liqT] = heatIntoLiquid(t) / (y[OX.liqMass] * t.cpLiq);
    f[OX.gasV] = vOut + t.vLiq * f[OX.liqT] * (RHO_OX_D + 2 * RHO_OX_E * y[OX.liqT]) / t.rhoLiq;
    const dV = f[OX.gasV];
    f[OX.heMass] = (p * dV - sumGas + dV * p * ko / (t.rGas * (mHe + mdo))) / lO;
    f[OX.gasT] = (f[OX.heMass] * (hIn - CV_HELIUM * tGas) + sumGas - p * dV) / ko;
    f[OX.p] = 0;
    if (this.blowdownOx) this.blowdownRates(OX, mHe + mdo, t.rGas, ko, sumGas, y, f);
    wallRates(t, y, f, OX, this.SPWKO, this.MAWGO, this.MTWGO, false);
  }
  /** Fuel rates: helium mass and gas temperature, liquid temperature, gas volume, walls. */
  fuelRates(t, y, f) {
    const mHe = y[FU.heMass];
    const tGas = y[FU.gasT];
    const hIn = CP_HELIUM * this.THEINB;
    const vOut = -1 * f[FU.liqMass] / t.rhoLiq;
    const sumLiq = heatIntoLiquid(t);
    const vRate = RHO_FU_D * t.vLiq * sumLiq / (y[FU.liqMass] * t.cpLiq * t.rhoLiq) + vOut;
    const fb = vRate * tGas / y[FU.gasV];
    f[FU.p] = 0;
    f[FU.heMass] = (-1 * heatIntoGas(t) + mHe * CV_HELIUM * fb + vRate * y[FU.p]) / hIn;
    f[FU.gasT] = -f[FU.heMass] * tGas / mHe + fb;
    f[FU.liqT] = sumLiq / (t.cpLiq * y[FU.liqMass]);
    f[FU.gasV] = f[FU.liqT] * RHO_FU_D * t.vLiq / t.rhoLiq + vOut;
    if (this.blowdownFu) this.blowdownRates(FU, mHe, R_HELIUM, mHe * CV_HELIUM, heatIntoGas(t), y, f);
    wallRates(t, y, f, FU, this.SPWKB, this.MAWGB, this.MTWGB, true);
  }
  /**
   * Blowdown (manual eq. 11.47–11.49; 11.49's second term needs the T that p = mRT/V gives): a
   * closed gas volume of mass m, gas constant r and heat capacity mcv, heated by q, expanding at
   * the gas-volume rate already in f.
   */
  blowdownRates(s, m, r, mcv, q, y, f) {
    const v = y[s.gasV];
    const dV = f[s.gasV];
    f[s.heMass] = 0;
    f[s.gasT] = (q - y[s.p] * dV) / mcv;
    f[s.p] = m * r * f[s.gasT] / v - m * r * y[s.gasT] * dV / (v * v);
  }
};

// worker/models/rocketpropulsion/fluid-flow-valve.ts
var PRESSURE_LOSS_REFERENCE_FLOW = 5;
var LOCALTIME_PER_STEP = 0.5;
var NO_FLOW = 1e-6;
var BAR_TO_PA = 1e5;
var FluidFlowValve = class extends defineModel({
  className: "org.opensimkit.models.rocketpropulsion.FluidFlowValve",
  solver: { name: "none", maxStep: 10, minStep: 1e-3 },
  lists: ["timeStep"],
  summary: "Liquid flow control valve (flow = reference flow x control signal)",
  ports: {
    inputPort: { type: "PureLiquidPort", direction: "in", description: "Liquid inlet" },
    outputPort: { type: "PureLiquidPort", direction: "out", description: "Liquid outlet" },
    controlPort: { type: "AnalogPort", direction: "in", description: "Control signal (0..1)" }
  },
  variables: {
    massflow: manipulatable.double("kg/s", "Mass flow through the valve"),
    referencePressureLoss: manipulatable.double("Pa", "Pressure loss at the reference flow", { xmlUnit: "bar" }),
    referenceMassFlow: manipulatable.double("kg/s", "Flow at control signal 1"),
    fluid: readable.string("Liquid passing the valve"),
    ...lineStateVariables("readable"),
    mfout: readable.double("kg/s", "Outlet mass flow"),
    localtime: readable.double("", "Step counter: +0.5 per time step"),
    controlValue: readable.double("", "Control signal read from the control port"),
    DP: readable.double("Pa", "Pressure drop across the valve")
  }
}) {
  init() {
    this.massflow = 0;
    this.localtime = 0;
    this.referencePressureLoss *= BAR_TO_PA;
  }
  timeStep(_time, dt) {
    this.readInputs();
    if (this.mfin > NO_FLOW) {
      this.massflow = this.commandedFlow();
      this.DP = this.pressureLoss(this.massflow);
      this.writeOutput(this.pin - this.DP, this.massflow);
    }
    this.localtime += this.ctx.quirks.clockHalfSecondPerStep ? LOCALTIME_PER_STEP : dt;
    return STEP_OK;
  }
  iterationStep() {
    this.readInputs();
    this.massflow = this.commandedFlow();
    if (this.mfin <= NO_FLOW) {
      this.writeOutput(this.pin, this.mfin);
      return STEP_OK;
    }
    this.DP = this.pressureLoss(this.mfin);
    this.writeOutput(this.pin - this.DP, this.massflow);
    return STEP_OK;
  }
  backIterStep() {
    this.readControl();
    const bad = rejectsBoundaryDemand(this.outputPort, "port 1", this.name, this.ctx.log);
    if (this.localtime === 0) this.massflow = this.outputPort.boundaryMassflow;
    demandMassflow(this.inputPort, this.outputPort.boundaryFluid, this.massflow);
    return bad ? STEP_ERROR : STEP_OK;
  }
  /** The control signal, clamped below at 0 (OSK has no upper clamp: a value > 1 opens further). */
  readControl() {
    const c = this.controlPort.analogValue;
    this.controlValue = c < 0 ? 0 : c;
  }
  readInputs() {
    this.readControl();
    const inp = this.inputPort;
    this.fluid = inp.fluid;
    this.pin = inp.pressure;
    this.tin = inp.temperature;
    this.mfin = inp.massflow;
  }
  /** Both profiles: until the first time step has run, the valve passes its inflow unchanged (the start-up iteration). */
  commandedFlow() {
    return this.localtime === 0 ? this.mfin : this.referenceMassFlow * this.controlValue;
  }
  pressureLoss(flow) {
    return this.referencePressureLoss * flow / (this.ctx.quirks.valveFixedReferenceFlow ? PRESSURE_LOSS_REFERENCE_FLOW : this.referenceMassFlow);
  }
  writeOutput(pout, mfout) {
    this.pout = pout;
    this.tout = this.tin;
    this.mfout = mfout;
    this.outputPort.setOutput(this.fluid, this.pout, this.tout, this.mfout);
  }
};

// worker/models/rocketpropulsion/two-channel-controller.ts
var CONTROLLER_PORTS = {
  controlPort1: { type: "AnalogPort", direction: "out", description: "Control value of channel 1" },
  controlPort2: { type: "AnalogPort", direction: "out", description: "Control value of channel 2" }
};
var CONTROL_RANGE_VARIABLES = {
  controlRangeMax: manipulatable.double("", "Upper limit of the control values"),
  controlRangeMin: manipulatable.double("", "Lower limit of the control values")
};
var CONTROL_OUTPUT_VARIABLES = {
  controlValue1: readable.double("", "Control value of channel 1"),
  controlValue2: readable.double("", "Control value of channel 2"),
  localtime: readable.double("s", "Controller clock")
};
var TwoChannelController = class extends Model {
  timeStep(_time, dt) {
    const first = this.localtime === 0;
    this.localtime += dt;
    if (first) return STEP_OK;
    this.updateControl(dt);
    this.writePorts();
    return STEP_OK;
  }
  regulStep() {
    this.writePorts();
    return STEP_OK;
  }
  writePorts() {
    this.controlPort1.analogValue = this.controlValue1;
    this.controlPort2.analogValue = this.controlValue2;
  }
};

// worker/models/rocketpropulsion/engine-controller.ts
var RAMP_DECREMENT = 1e-3;
var RAMP_PERIOD = 0.5;
var RAMP_DURATION = 200;
var EngineController = class extends defineModel(
  {
    className: "org.opensimkit.models.rocketpropulsion.EngineController",
    solver: { name: "none", maxStep: 10, minStep: 1e-3 },
    lists: ["timeStep", "regulStep"],
    summary: "Engine controller (linear ramp-down of both valve commands)",
    ports: CONTROLLER_PORTS,
    variables: {
      ...CONTROL_RANGE_VARIABLES,
      controlValue1Nom: manipulatable.double("", "Nominal control value of channel 1"),
      controlValue2Nom: manipulatable.double("", "Nominal control value of channel 2"),
      controlValueActual: readable.double("", "Ramp value, from controlRangeMax down to controlRangeMin"),
      ...CONTROL_OUTPUT_VARIABLES
    }
  },
  TwoChannelController
) {
  init() {
    this.localtime = 0;
    this.controlValueActual = this.controlRangeMax;
    this.setChannels();
  }
  updateControl(dt) {
    const fall = this.ctx.quirks.controllerRamp500s ? RAMP_DECREMENT * dt / RAMP_PERIOD : (this.controlRangeMax - this.controlRangeMin) * dt / RAMP_DURATION;
    this.controlValueActual = this.controlValueActual - fall;
    if (this.controlValueActual < this.controlRangeMin) this.controlValueActual = this.controlRangeMin;
    this.setChannels();
  }
  setChannels() {
    this.controlValue1 = this.controlValueActual * this.controlValue1Nom;
    this.controlValue2 = this.controlValueActual * this.controlValue2Nom;
  }
};

// worker/models/rocketpropulsion/interval-controller.ts
var SETS = 10;
var START = 0;
var END = 1;
var VALUE = 2;
var SETTING_FIELDS = [1, 2].map(
  (chan) => Array.from({ length: SETS }, (_, s) => `ctrlSet${s}Chan${chan}`)
);
function settingVariables() {
  const v = {};
  SETTING_FIELDS.forEach(
    (names, c) => names.forEach((n, s) => v[n] = manipulatable.array(3, "", `Channel ${c + 1}, setting ${s}: [start s, end s, value]`))
  );
  return v;
}
var IntervalController = class extends defineModel(
  {
    className: "org.opensimkit.models.rocketpropulsion.IntervalController",
    solver: { name: "none", maxStep: 10, minStep: 1e-3 },
    lists: ["timeStep", "regulStep"],
    summary: "Interval controller (valve commands from a table of time intervals)",
    ports: CONTROLLER_PORTS,
    variables: { ...CONTROL_RANGE_VARIABLES, ...CONTROL_OUTPUT_VARIABLES, ...settingVariables() }
  },
  TwoChannelController
) {
  init() {
    this.localtime = 0;
    this.controlValue1 = this.setting(1, 0)[VALUE];
    this.controlValue2 = this.setting(2, 0)[VALUE];
    const log = this.ctx.log;
    log.debug(`Time ${this.localtime}`, this.name);
    log.debug(`Init ${this.controlValue1}`, this.name);
    log.debug(`Init ${this.controlValue2}`, this.name);
    for (let s = 0; s < SETS; s++) {
      const v = this.setting(1, s);
      log.debug(`TheValues${v[0]} ${v[1]} ${v[2]}`, this.name);
    }
  }
  updateControl() {
    this.controlValue1 = this.clamp(this.scheduledValue(1, this.controlValue1));
    this.controlValue2 = this.clamp(this.scheduledValue(2, this.controlValue2));
  }
  /**
   * The channel's value at the current clock: the value of the last set whose start is reached.
   * OSK 3.7 behaviour, kept in both profiles: only set 9's end time is used (the output is 0 from then on), and sets left
   * at [0, 0, 0] always match, so all ten must be given in ascending start order.
   */
  scheduledValue(chan, current) {
    const t = this.localtime;
    let cv = current;
    for (let s = 0; s < SETS; s++) {
      const v = this.setting(chan, s);
      if (t >= v[START]) cv = v[VALUE];
    }
    if (t >= this.setting(chan, SETS - 1)[END]) cv = 0;
    return cv;
  }
  /** Read through the field each time: `set` or the provider table may replace the array. */
  setting(chan, set) {
    return this[SETTING_FIELDS[chan - 1][set]];
  }
  clamp(cv) {
    let v = cv;
    if (v < this.controlRangeMin) v = this.controlRangeMin;
    if (v > this.controlRangeMax) v = this.controlRangeMax;
    return v;
  }
};

// worker/physics/atmosphere.ts
var R_AIR = 286.9;
var CELSIUS_TO_KELVIN = 273.15;
var TROPOPAUSE = 11e3;
var UPPER_STRATOSPHERE = 25e3;
var LOWER_STRATOSPHERE_P0_KPA = 22.65;
var OSK37_LOWER_STRATOSPHERE_P0_KPA = 22.56;
function nasaAtmosphere(alt, out, osk37Constant) {
  let ta;
  let pKpa;
  if (alt <= TROPOPAUSE) {
    ta = 15.04 - 649e-5 * alt;
    pKpa = 101.29 * javaPow((ta + CELSIUS_TO_KELVIN) / 288.08, 5.256);
  } else if (alt > TROPOPAUSE && alt < UPPER_STRATOSPHERE) {
    ta = -56.46;
    pKpa = (osk37Constant ? OSK37_LOWER_STRATOSPHERE_P0_KPA : LOWER_STRATOSPHERE_P0_KPA) * Math.exp(1.73 - 157e-6 * alt);
  } else if (alt >= UPPER_STRATOSPHERE) {
    ta = -131.21 + 299e-5 * alt;
    pKpa = 2.488 * javaPow((ta + CELSIUS_TO_KELVIN) / 216.6, -11.388);
  } else {
    return false;
  }
  out.Ta = ta;
  out.pa = pKpa * 1e3;
  out.rhoa = out.pa / (R_AIR * (ta + CELSIUS_TO_KELVIN));
  return true;
}

// worker/models/rocketpropulsion/engine.ts
var G_LOAD3 = 9.81;
var LOCALTIME_PER_STEP2 = 0.5;
var ENGINE_OFF_THRUST = 100;
var FLOW_SEPARATION_CF = 1;
var SUMMERFIELD_RATIO = 0.4;
var FLOW_TOLERANCE = 5e-3;
var NEWTON_START_PE = 1e3;
var NEWTON_FALLBACK_PE = 100;
var NEWTON_TOLERANCE = 1e-5;
var NEWTON_MAX_ITER = 100;
function characteristicVelocity(of) {
  return -0.1481 * javaPowInt(of, 6) + 4.3126 * javaPowInt(of, 5) - 50.87 * javaPowInt(of, 4) + 309.5 * javaPowInt(of, 3) - 1011.1 * javaPowInt(of, 2) + 1549.9 * of + 880.12;
}
var OF_FIT_RANGE = [0.5, 4];
function beyondFitRange(of) {
  const edge = of < OF_FIT_RANGE[0] ? OF_FIT_RANGE[0] : OF_FIT_RANGE[1];
  const share = (x) => of < OF_FIT_RANGE[0] ? x / (1 + x) : 1 / (1 + x);
  return { cstar: characteristicVelocity(edge) * Math.sqrt(share(of) / share(edge)), k: isentropicExponent(edge) };
}
function isentropicExponent(of) {
  return -7e-7 * javaPowInt(of, 6) - 1e-4 * javaPowInt(of, 5) + 34e-4 * javaPowInt(of, 4) - 0.0324 * javaPowInt(of, 3) + 0.1493 * javaPowInt(of, 2) - 0.3251 * of + 1.5081;
}
function areaRatioNewtonStep(x, k, epsOverT1, spuriousTerm) {
  const xPowA = javaPow(x, (k - 1) / k);
  const xPowB = javaPow(x, -1 / k);
  const u = 1 - xPowA;
  const uPowHalf = javaPow(u, -0.5);
  const f = epsOverT1 - xPowB * uPowHalf;
  const first = -1 / k * javaPow(x, -1 - 1 / k) * uPowHalf;
  const slope = (spuriousTerm ? epsOverT1 : 0) - first + xPowB * (-((k - 1) / (2 * k)) * javaPow(x, (k - 1) / k - 1) * javaPow(u, -1.5));
  return x - f / slope;
}
var R2 = readable;
var Engine = class extends defineModel({
  className: "org.opensimkit.models.rocketpropulsion.Engine",
  solver: { name: "none", maxStep: 10, minStep: 1e-3 },
  lists: ["timeStep"],
  summary: "Bipropellant rocket engine (thrust from c*, cf and the propellant inflows)",
  ports: {
    inputPortFuel: { type: "PureLiquidPort", direction: "in", description: "Fuel inlet" },
    inputPortOxidizer: { type: "PureLiquidPort", direction: "in", description: "Oxidizer inlet" }
  },
  variables: {
    referenceForce: manipulatable.double("N", "Reference thrust"),
    ingnitionFuelFlow: manipulatable.double("kg/s", "Fuel flow demanded at ignition"),
    ingnitionOxidizerFlow: manipulatable.double("kg/s", "Oxidizer flow demanded at ignition"),
    alt: manipulatable.double("m", "Altitude above ground for the ambient pressure"),
    ISP: R2.double("s", "Specific impulse"),
    pin0: R2.double("Pa", "Fuel inlet pressure"),
    tin0: R2.double("K", "Fuel inlet temperature"),
    pin1: R2.double("Pa", "Oxidizer inlet pressure"),
    tin1: R2.double("K", "Oxidizer inlet temperature"),
    mfin0: R2.double("kg/s", "Fuel inflow"),
    mfin1: R2.double("kg/s", "Oxidizer inflow"),
    requestedFuelFlow: R2.double("kg/s", "Fuel flow demanded from upstream"),
    requestedOxFlow: R2.double("kg/s", "Oxidizer flow demanded from upstream"),
    thrust: R2.double("N", "Engine thrust"),
    OF: R2.double("", "Mixture ratio oxidizer/fuel"),
    localtime: R2.double("", "Step counter: +0.5 per time step"),
    Ta: R2.double("\xB0C", "Ambient temperature"),
    pa: R2.double("Pa", "Ambient pressure"),
    rhoa: R2.double("kg/m^3", "Ambient density"),
    cstar: R2.double("m/s", "Characteristic velocity"),
    cf: R2.double("", "Thrust coefficient"),
    areaRatio: R2.double("", "Nozzle area ratio (assumed)", { initial: 100 }),
    etaCstar: R2.double("", "Combustion efficiency", { initial: 0.94 }),
    etaCf: R2.double("", "Thrust coefficient efficiency", { initial: 0.99 }),
    thrustVector: R2.array(4, "N", "Thrust and its direction x, y, z in the body frame"),
    pc: R2.double("Pa", "Chamber pressure"),
    pe: R2.double("Pa", "Nozzle exit pressure"),
    k: R2.double("", "Ratio of specific heats of the exhaust")
  }
}) {
  init() {
    this.localtime = 0;
    const v = this.thrustVector;
    v[0] = 0;
    v[1] = 1;
    v[2] = 0;
    v[3] = 0;
  }
  timeStep(_time, dt) {
    this.localtime += this.ctx.quirks.clockHalfSecondPerStep ? LOCALTIME_PER_STEP2 : dt;
    this.mfin0 = this.inputPortFuel.massflow;
    this.mfin1 = this.inputPortOxidizer.massflow;
    this.requestedFuelFlow = this.mfin0;
    this.requestedOxFlow = this.mfin1;
    if (this.mfin0 === 0 || this.mfin1 === 0) {
      this.thrust = this.ctx.quirks.engineOffPlaceholderThrust ? ENGINE_OFF_THRUST : 0;
      if (!this.ctx.quirks.engineOffPlaceholderThrust) this.ISP = 0;
      this.OF = 1;
      this.cstar = 0;
      this.cf = 0;
      this.writeThrustVector();
      return STEP_OK;
    }
    if (!nasaAtmosphere(this.alt, this, this.ctx.quirks.atmosphereStratosphere2256)) {
      this.ctx.log.error("Engine: Negative altitude", this.name);
      return STEP_AGAIN;
    }
    this.OF = this.mfin1 / this.mfin0;
    this.pin0 = this.inputPortFuel.pressure;
    this.pin1 = this.inputPortOxidizer.pressure;
    this.pc = 0.5 * (this.pin0 + this.pin1);
    if (this.ctx.quirks.engineFitsUnbounded || this.OF >= OF_FIT_RANGE[0] && this.OF <= OF_FIT_RANGE[1]) {
      this.cstar = characteristicVelocity(this.OF);
      this.k = isentropicExponent(this.OF);
    } else {
      this.ctx.log.warnOnce(`Engine: mixture ratio OF outside the c* and k fits' range ${OF_FIT_RANGE.join("\u2013")}: c* extrapolated as a diluted mixture, k held at the range edge`, this.name);
      ({ cstar: this.cstar, k: this.k } = beyondFitRange(this.OF));
    }
    const k = this.k;
    this.pe = this.newton(k, this.areaRatio, this.pc);
    if (this.pe < SUMMERFIELD_RATIO * this.pa) {
      this.ctx.log.debug("Engine: Flow separation in nozzle. Thrust value is not realistic", this.name);
      this.cf = FLOW_SEPARATION_CF;
    } else {
      this.cf = javaPow(
        2 * k * k / (k - 1) * javaPow(2 / (k + 1), (k + 1) / (k - 1)) * (1 - javaPow(this.pe / this.pc, (k - 1) / k)),
        0.5
      ) + (this.pe - this.pa) * this.areaRatio / this.pc;
    }
    this.thrust = (this.mfin0 + this.mfin1) * this.cstar * this.etaCstar * this.cf * this.etaCf;
    this.ISP = this.cstar * this.etaCstar * this.cf * this.etaCf / G_LOAD3;
    this.writeThrustVector();
    return STEP_OK;
  }
  /**
   * Nozzle exit pressure [Pa] for exponent k, area ratio ε and chamber pressure pc, by Newton's
   * method on x = pe/pc (isentropic 1-D flow). Also stores it in `pe`, as OSK does.
   */
  newton(k, areaRatio, pc) {
    const t1 = javaPow(2 / (k + 1), 1 / (k - 1)) * javaPow((k + 1) / (k - 1), -0.5);
    const epsOverT1 = areaRatio / t1;
    let x = NEWTON_START_PE / pc;
    let prev = 0;
    let i = 0;
    while (Math.abs(prev - x) > NEWTON_TOLERANCE || i === 0) {
      i += 1;
      prev = x;
      x = areaRatioNewtonStep(prev, k, epsOverT1, this.ctx.quirks.engineNewtonSpuriousTerm);
      if (i >= NEWTON_MAX_ITER || x < 0) {
        x = NEWTON_FALLBACK_PE / pc;
        this.ctx.log.debug("Engine: Iteration for nozzle exit pressure, no solution found", this.name);
        break;
      }
    }
    this.pe = x * pc;
    return this.pe;
  }
  iterationStep() {
    const fuel = this.inputPortFuel;
    const ox = this.inputPortOxidizer;
    this.pin0 = fuel.pressure;
    this.tin0 = fuel.temperature;
    this.mfin0 = fuel.massflow;
    this.pin1 = ox.pressure;
    this.tin1 = ox.temperature;
    this.mfin1 = ox.massflow;
    if (Math.abs(this.mfin0 - this.requestedFuelFlow) < FLOW_TOLERANCE && Math.abs(this.mfin1 - this.requestedOxFlow) < FLOW_TOLERANCE) {
      return STEP_OK;
    }
    this.requestedFuelFlow = this.mfin0;
    this.requestedOxFlow = this.mfin1;
    return STEP_AGAIN;
  }
  backIterStep() {
    if (this.localtime === 0) {
      this.requestedFuelFlow = this.ingnitionFuelFlow;
      this.requestedOxFlow = this.ingnitionOxidizerFlow;
    }
    this.inputPortFuel.setBoundary("Fuel", NO_BOUNDARY, NO_BOUNDARY, this.requestedFuelFlow);
    this.inputPortOxidizer.setBoundary("Oxidizer", NO_BOUNDARY, NO_BOUNDARY, this.requestedOxFlow);
    return STEP_OK;
  }
  /** Element-wise: the provider/subscriber table hands this very array to the structure. */
  writeThrustVector() {
    const v = this.thrustVector;
    v[0] = this.thrust;
    v[1] = 1;
    v[2] = 0;
    v[3] = 0;
  }
};

// worker/physics/mat3.ts
function zeroMat3() {
  return [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0]
  ];
}

// worker/physics/eci-ecef-zeile.ts
var GMST_J2000 = 1.74476716333061;
var OMEGA_EARTH = 7.2921158553 * 1e-5;
var SECONDS_PER_DAY = 60 * 60 * 24;
var TT_MINUS_TAI = 32.184;
var ZEILE_TT_MINUS_TAI = 32.194;
var TAI_MINUS_GPS = 19;
var ZEILE_PI = 3.14159265;
function zeileMatMul(a, b) {
  const r = zeroMat3();
  for (let i = 0; i < 3; i++) {
    const ai = a[i];
    for (let j = 0; j < 3; j++) {
      r[i][j] = ai[0] * b[0][j] + ai[1] * b[1][j] + ai[2] * b[2][j];
    }
  }
  return r;
}
function matVec(m, v, out) {
  for (let i = 0; i < 3; i++) {
    const mi = m[i];
    out[i] = mi[0] * v[0] + mi[1] * v[1] + mi[2] * v[2];
  }
}
function arcsecToRad(x, pi) {
  return x / 3600 * pi / 180;
}
function zeileGmst(jd2000Ut1) {
  return GMST_J2000 + OMEGA_EARTH * 86400 * (jd2000Ut1 + 0.5);
}
function zeileEciToEcef(jd2000, ut1MinusUtc, leapSeconds, rEci, vEci, rEcef, vEcef, options = {}) {
  const { ttMinusTai = ZEILE_TT_MINUS_TAI, pi = ZEILE_PI, apparent = false } = options;
  const jd2000Ut1 = jd2000 + ut1MinusUtc / SECONDS_PER_DAY - 0.5;
  const jd2000Tt = jd2000 + (leapSeconds + ttMinusTai + TAI_MINUS_GPS) / SECONDS_PER_DAY - 0.5;
  const t = jd2000Tt / 36525;
  const t2 = Math.pow(t, 2);
  const t3 = Math.pow(t, 3);
  let zeta = 2306.2181 * t + 0.30188 * t2 + 0.017998 * t3;
  let th = 2004.3109 * t - 0.42665 * t2 - 0.041833 * t3;
  let z = zeta + 0.7928 * t2 + 205e-6 * t3;
  zeta = arcsecToRad(zeta, pi);
  th = arcsecToRad(th, pi);
  z = arcsecToRad(z, pi);
  const sz = Math.sin(z);
  const cz = Math.cos(z);
  const sc = Math.sin(zeta);
  const cc = Math.cos(zeta);
  const st = Math.sin(th);
  const ct = Math.cos(th);
  const p = [
    [-sz * sc + cz * ct * cc, -sz * cc - cz * ct * sc, -cz * st],
    [cz * sc + sz * ct * cc, cz * cc - sz * ct * sc, -sz * st],
    [st * cc, -st * sc, ct]
  ];
  let om = 125 * 3600 + 2 * 60 + 40.28 - (1934 * 3600 + 8 * 60 + 10.539) * t + 7.455 * t2 + 8e-3 * t3;
  om = arcsecToRad(om, pi);
  const dp = -17.2 / 3600 * pi / 180 * Math.sin(om);
  const de = 9.203 / 3600 * pi / 180 * Math.cos(om);
  const e = 23.43929111 * pi / 180;
  const ce = Math.cos(e);
  const se = Math.sin(e);
  const ced = Math.cos(e + de);
  const sed = Math.sin(e + de);
  const cdp = Math.cos(dp);
  const sdp = Math.sin(dp);
  const n = [
    [cdp, -ce * sdp, -se * sdp],
    [ced * sdp, ce * ced * cdp + se * sed, se * ced * cdp - ce * sed],
    [sed * sdp, ce * sed * cdp - se * ced, se * sed * cdp + ce * ced]
  ];
  const gmst = zeileGmst(jd2000Ut1);
  const earthAngle = apparent ? gmst + dp * ce : gmst;
  const cg = Math.cos(earthAngle);
  const sg = Math.sin(earthAngle);
  const theta = [
    [cg, sg, 0],
    [-sg, cg, 0],
    [0, 0, 1]
  ];
  const u = zeileMatMul(zeileMatMul(theta, n), p);
  const thetaDot = zeileMatMul(ROTATION_RATE_GENERATOR, theta);
  for (const row of thetaDot) for (let j = 0; j < 3; j++) row[j] = row[j] * OMEGA_EARTH;
  const uDot = zeileMatMul(zeileMatMul(thetaDot, n), p);
  matVec(u, rEci, rEcef);
  const a = [0, 0, 0];
  const b = [0, 0, 0];
  matVec(u, vEci, a);
  matVec(uDot, rEci, b);
  for (let i = 0; i < 3; i++) vEcef[i] = a[i] + b[i];
  return { jd2000Ut1, gmst };
}
var ROTATION_RATE_GENERATOR = [
  [0, 1, 0],
  [-1, 0, 0],
  [0, 0, 0]
];

// worker/physics/geodetic.ts
var WGS84_A = 6378137;
var WGS84_E = 0.0818191908426;
var OSK37_WGS84_E = 0.08181919;
function bowringLatLonAlt(x, y, z, out = [0, 0, 0], e = OSK37_WGS84_E) {
  const a = WGS84_A;
  const b = a * Math.sqrt(1 - Math.pow(e, 2));
  const ePrimeSq = (Math.pow(a, 2) - Math.pow(b, 2)) / Math.pow(b, 2);
  const p = Math.sqrt(Math.pow(x, 2) + Math.pow(y, 2));
  const theta = Math.atan(z * a / (p * b));
  const lat = Math.atan(
    (z + ePrimeSq * b * Math.pow(Math.sin(theta), 3)) / (p - Math.pow(e, 2) * a * Math.pow(Math.cos(theta), 3))
  );
  const n = a / Math.sqrt(1 - Math.pow(e, 2) * Math.pow(Math.sin(lat), 2));
  out[0] = lat;
  out[1] = Math.atan2(y, x);
  out[2] = p / Math.cos(lat) - n;
  return out;
}

// worker/physics/jat-earth-ref.ts
var PI = Math.acos(-1);
var DEG2RAD = PI / 180;
var ARCSEC2RAD = PI / 648e3;
var PI2 = 2 * PI;
var MJD_J2000 = 51544.5;
var SECONDS_PER_DAY2 = 86400;
var SEC_TO_DAYS = 11574074074074073e-21;
var TT_MINUS_TAI2 = 32.184;
var REV = 1296e3;
function frac(x) {
  return x - Math.floor(x);
}
function modulo(x, y) {
  return y * frac(x / y);
}
var JAT_LEAP_SECONDS = [
  [51179, 32],
  [50630, 31],
  [50083, 30],
  [49534, 29],
  [49169, 28],
  [48804, 27],
  [48257, 26],
  [47892, 25],
  [47161, 24],
  [46247, 23],
  [45516, 22],
  [45151, 21],
  [44786, 20],
  [44239, 19],
  [43874, 18],
  [43509, 17],
  [43144, 16],
  [42778, 15],
  [42413, 14],
  [42048, 13],
  [41683, 12],
  [41499, 11],
  [41317, 10]
];
var LEAP_SECONDS = [
  [57754, 37],
  [57204, 36],
  [56109, 35],
  [54832, 34],
  [53736, 33],
  ...JAT_LEAP_SECONDS
];
function taiMinusUtc(mjdUtc, jatTable = true) {
  for (const [start, seconds] of jatTable ? JAT_LEAP_SECONDS : LEAP_SECONDS) if (mjdUtc >= start) return seconds;
  return 0;
}
function utcToTt(mjdUtc, jatTable = true) {
  return mjdUtc + (taiMinusUtc(mjdUtc, jatTable) + TT_MINUS_TAI2) / SECONDS_PER_DAY2;
}
var JatTime = class {
  /** `jatLeapTable`: JAT's table that ends in 1999 (OSK 3.7), else the full one. */
  constructor(mjdUtcStart, jatLeapTable = true) {
    this.jatLeapTable = jatLeapTable;
    this.MJD_UTC_START = mjdUtcStart;
    this.MJD_UTC = mjdUtcStart;
    this.MJD_TT = utcToTt(mjdUtcStart, jatLeapTable);
    this.MJD_UT1 = this.MJD_UTC + this.UT1_UTC / SECONDS_PER_DAY2;
  }
  jatLeapTable;
  sim_time = 0;
  UT1_UTC = 0;
  MJD_UTC_START;
  MJD_UTC;
  MJD_TT;
  MJD_UT1;
  update(simSeconds) {
    this.sim_time = simSeconds;
    this.MJD_UTC = this.MJD_UTC_START + simSeconds * SEC_TO_DAYS;
    this.MJD_TT = utcToTt(this.MJD_UTC, this.jatLeapTable);
    this.MJD_UT1 = this.MJD_UTC + this.UT1_UTC / SECONDS_PER_DAY2;
  }
};
function rotation(axis, angle) {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const ms = -1 * s;
  const r = zeroMat3();
  for (let i = 0; i < 3; i++) r[i][i] = c;
  if (axis === 1) {
    r[0][0] = 1;
    r[1][2] = s;
    r[2][1] = ms;
  } else if (axis === 2) {
    r[1][1] = 1;
    r[0][2] = ms;
    r[2][0] = s;
  } else {
    r[2][2] = 1;
    r[0][1] = s;
    r[1][0] = ms;
  }
  return r;
}
function jatMatMul(a, b) {
  const r = zeroMat3();
  for (let j = 0; j < 3; j++) {
    for (let i = 0; i < 3; i++) {
      const ai = a[i];
      let s = 0;
      for (let k = 0; k < 3; k++) s += ai[k] * b[k][j];
      r[i][j] = s;
    }
  }
  return r;
}
var NUTATION_TERMS = [
  [0, 0, 0, 0, 1, -1719960, -1742, 920250, 89],
  [0, 0, 0, 0, 2, 20620, 2, -8950, 5],
  [-2, 0, 2, 0, 1, 460, 0, -240, 0],
  [2, 0, -2, 0, 0, 110, 0, 0, 0],
  [-2, 0, 2, 0, 2, -30, 0, 10, 0],
  [1, -1, 0, -1, 0, -30, 0, 0, 0],
  [0, -2, 2, -2, 1, -20, 0, 10, 0],
  [2, 0, -2, 0, 1, 10, 0, 0, 0],
  [0, 0, 2, -2, 2, -131870, -16, 57360, -31],
  [0, 1, 0, 0, 0, 14260, -34, 540, -1],
  [0, 1, 2, -2, 2, -5170, 12, 2240, -6],
  [0, -1, 2, -2, 2, 2170, -5, -950, 3],
  [0, 0, 2, -2, 1, 1290, 1, -700, 0],
  [2, 0, 0, -2, 0, 480, 0, 10, 0],
  [0, 0, 2, -2, 0, -220, 0, 0, 0],
  [0, 2, 0, 0, 0, 170, -1, 0, 0],
  [0, 1, 0, 0, 1, -150, 0, 90, 0],
  [0, 2, 2, -2, 2, -160, 1, 70, 0],
  [0, -1, 0, 0, 1, -120, 0, 60, 0],
  [-2, 0, 0, 2, 1, -60, 0, 30, 0],
  [0, -1, 2, -2, 1, -50, 0, 30, 0],
  [2, 0, 0, -2, 1, 40, 0, -20, 0],
  [0, 1, 2, -2, 1, 40, 0, -20, 0],
  [1, 0, 0, -1, 0, -40, 0, 0, 0],
  [2, 1, 0, -2, 0, 10, 0, 0, 0],
  [0, 0, -2, 2, 1, 10, 0, 0, 0],
  [0, 1, -2, 2, 0, -10, 0, 0, 0],
  [0, 1, 0, 0, 2, 10, 0, 0, 0],
  [-1, 0, 0, 1, 1, 10, 0, 0, 0],
  [0, 1, 2, -2, 0, -10, 0, 0, 0],
  [0, 0, 2, 0, 2, -22740, -2, 9770, -5],
  [1, 0, 0, 0, 0, 7120, 1, -70, 0],
  [0, 0, 2, 0, 1, -3860, -4, 2e3, 0],
  [1, 0, 2, 0, 2, -3010, 0, 1290, -1],
  [1, 0, 0, -2, 0, -1580, 0, -10, 0],
  [-1, 0, 2, 0, 2, 1230, 0, -530, 0],
  [0, 0, 0, 2, 0, 630, 0, -20, 0],
  [1, 0, 0, 0, 1, 630, 1, -330, 0],
  [-1, 0, 0, 0, 1, -580, -1, 320, 0],
  [-1, 0, 2, 2, 2, -590, 0, 260, 0],
  [1, 0, 2, 0, 1, -510, 0, 270, 0],
  [0, 0, 2, 2, 2, -380, 0, 160, 0],
  [2, 0, 0, 0, 0, 290, 0, -10, 0],
  [1, 0, 2, -2, 2, 290, 0, -120, 0],
  [2, 0, 2, 0, 2, -310, 0, 130, 0],
  [0, 0, 2, 0, 0, 260, 0, -10, 0],
  [-1, 0, 2, 0, 1, 210, 0, -100, 0],
  [-1, 0, 0, 2, 1, 160, 0, -80, 0],
  [1, 0, 0, -2, 1, -130, 0, 70, 0],
  [-1, 0, 2, 2, 1, -100, 0, 50, 0],
  [1, 1, 0, -2, 0, -70, 0, 0, 0],
  [0, 1, 2, 0, 2, 70, 0, -30, 0],
  [0, -1, 2, 0, 2, -70, 0, 30, 0],
  [1, 0, 2, 2, 2, -80, 0, 30, 0],
  [1, 0, 0, 2, 0, 60, 0, 0, 0],
  [2, 0, 2, -2, 2, 60, 0, -30, 0],
  [0, 0, 0, 2, 1, -60, 0, 30, 0],
  [0, 0, 2, 2, 1, -70, 0, 30, 0],
  [1, 0, 2, -2, 1, 60, 0, -30, 0],
  [0, 0, 0, -2, 1, -50, 0, 30, 0],
  [1, -1, 0, 0, 0, 50, 0, 0, 0],
  [2, 0, 2, 0, 1, -50, 0, 30, 0],
  [0, 1, 0, -2, 0, -40, 0, 0, 0],
  [1, 0, -2, 0, 0, 40, 0, 0, 0],
  [0, 0, 0, 1, 0, -40, 0, 0, 0],
  [1, 1, 0, 0, 0, -30, 0, 0, 0],
  [1, 0, 2, 0, 0, 30, 0, 0, 0],
  [1, -1, 2, 0, 2, -30, 0, 10, 0],
  [-1, -1, 2, 2, 2, -30, 0, 10, 0],
  [-2, 0, 0, 0, 1, -20, 0, 10, 0],
  [3, 0, 2, 0, 2, -30, 0, 10, 0],
  [0, -1, 2, 2, 2, -30, 0, 10, 0],
  [1, 1, 2, 0, 2, 20, 0, -10, 0],
  [-1, 0, 2, -2, 1, -20, 0, 10, 0],
  [2, 0, 0, 0, 1, 20, 0, -10, 0],
  [1, 0, 0, 0, 2, -20, 0, 10, 0],
  [3, 0, 0, 0, 0, 20, 0, 0, 0],
  [0, 0, 2, 1, 2, 20, 0, -10, 0],
  [-1, 0, 0, 0, 2, 10, 0, -10, 0],
  [1, 0, 0, -4, 0, -10, 0, 0, 0],
  [-2, 0, 2, 2, 2, 10, 0, -10, 0],
  [-1, 0, 2, 4, 2, -20, 0, 10, 0],
  [2, 0, 0, -4, 0, -10, 0, 0, 0],
  [1, 1, 2, -2, 2, 10, 0, -10, 0],
  [1, 0, 2, 2, 1, -10, 0, 10, 0],
  [-2, 0, 2, 4, 2, -10, 0, 10, 0],
  [-1, 0, 4, 0, 2, 10, 0, 0, 0],
  [1, -1, 0, -2, 0, 10, 0, 0, 0],
  [2, 0, 2, -2, 1, 10, 0, -10, 0],
  [2, 0, 2, 2, 2, -10, 0, 0, 0],
  [1, 0, 0, 2, 1, -10, 0, 0, 0],
  [0, 0, 4, -2, 2, 10, 0, 0, 0],
  [3, 0, 2, -2, 2, 10, 0, 0, 0],
  [1, 0, 2, -2, 0, -10, 0, 0, 0],
  [0, 1, 2, 0, 1, 10, 0, 0, 0],
  [-1, -1, 0, 2, 1, 10, 0, 0, 0],
  [0, 0, -2, 0, 1, -10, 0, 0, 0],
  [0, 0, 2, -1, 2, -10, 0, 0, 0],
  [0, 1, 0, 2, 0, -10, 0, 0, 0],
  [1, 0, -2, -2, 0, -10, 0, 0, 0],
  [0, -1, 2, 0, 1, -10, 0, 0, 0],
  [1, 1, 0, -2, 1, -10, 0, 0, 0],
  [1, 0, -2, 2, 0, -10, 0, 0, 0],
  [2, 0, 0, 2, 0, 10, 0, 0, 0],
  [0, 0, 2, 4, 2, -10, 0, 0, 0],
  [0, 1, 0, 1, 0, 10, 0, 0, 0]
];
var JatEarthRef = class {
  use_moon = false;
  use_sun = false;
  dpsi = 0;
  deps = 0;
  Om = 0;
  x_pole = 0;
  y_pole = 0;
  /** As JAT's constructor, which evaluates the matrix once for the given epoch. */
  constructor(epoch) {
    this.eci2ecef(epoch);
  }
  meanObliquity(mjdTt) {
    const t = (mjdTt - MJD_J2000) / 36525;
    return DEG2RAD * (23.43929111 - (46.815 + (59e-5 - 1813e-6 * t) * t) * t / 3600);
  }
  precMatrix(mjdTt) {
    const mjd1 = MJD_J2000;
    const arcs = 1 / ARCSEC2RAD;
    const t = (mjd1 - MJD_J2000) / 36525;
    const dt = (mjdTt - mjd1) / 36525;
    const zeta = (2306.2181 + (1.39656 - 139e-6 * t) * t + (0.30188 - 344e-6 * t + 0.017998 * dt) * dt) * dt / arcs;
    const z = zeta + (0.7928 + 411e-6 * t + 205e-6 * dt) * dt * dt / arcs;
    const theta = (2004.3109 - (0.8533 + 217e-6 * t) * t - (0.42665 + 217e-6 * t + 0.041833 * dt) * dt) * dt / arcs;
    return jatMatMul(rotation(3, -z), jatMatMul(rotation(2, theta), rotation(3, -zeta)));
  }
  /** Sets dpsi, deps and Om for the epoch (IAU 1980 theory, IERS 1996 node). */
  nutAngles(mjdTt) {
    const t = (mjdTt - MJD_J2000) / 36525;
    const t2 = t * t;
    const t3 = t2 * t;
    const l = modulo(485866.733 + 1717915922633e-3 * t + 31.31 * t2 + 0.064 * t3, REV);
    const lp = modulo(1287099804e-3 + 129596581224e-3 * t - 0.577 * t2 - 0.012 * t3, REV);
    const f = modulo(335778.877 + 1739527263137e-3 * t - 13.257 * t2 + 0.011 * t3, REV);
    const d = modulo(1072261307e-3 + 1602961601328e-3 * t - 6.891 * t2 + 0.019 * t3, REV);
    this.Om = modulo(450160 - 69628902665e-4 * t + 7.4722 * t2 + 7702e-6 * t3 - 5939e-8 * t3 * t, REV);
    this.deps = 0;
    this.dpsi = 0;
    for (const c of NUTATION_TERMS) {
      const arg = (c[0] * l + c[1] * lp + c[2] * f + c[3] * d + c[4] * this.Om) * ARCSEC2RAD;
      this.dpsi += (c[5] + c[6] * t) * Math.sin(arg);
      this.deps += (c[7] + c[8] * t) * Math.cos(arg);
    }
    this.dpsi = 1e-5 * this.dpsi * ARCSEC2RAD;
    this.deps = 1e-5 * this.deps * ARCSEC2RAD;
    this.Om = this.Om * ARCSEC2RAD;
  }
  nutMatrix(mjdTt) {
    const eps = this.meanObliquity(mjdTt);
    this.nutAngles(mjdTt);
    return jatMatMul(rotation(1, -eps - this.deps), jatMatMul(rotation(3, -this.dpsi), rotation(1, eps)));
  }
  /** Equation of the equinoxes [rad] with JAT's two Ω terms ("Astro Almanac 96 modified"). */
  eqnEquinox(mjdTt) {
    this.nutAngles(mjdTt);
    return this.dpsi * Math.cos(this.meanObliquity(mjdTt)) + (2649e-6 * Math.sin(this.Om) + 63e-6 * Math.sin(2 * this.Om)) * ARCSEC2RAD;
  }
  /** Greenwich mean sidereal time [rad], 0..2π. */
  gmst(mjdUt1) {
    const mjd0 = Math.floor(mjdUt1);
    const ut1 = SECONDS_PER_DAY2 * (mjdUt1 - mjd0);
    const t0 = (mjd0 - MJD_J2000) / 36525;
    const t = (mjdUt1 - MJD_J2000) / 36525;
    const gmstSeconds = 24110.54841 + 8640184812866e-6 * t0 + 1.002737909350795 * ut1 + (0.093104 - 62e-7 * t) * t * t;
    let angle = PI2 * frac(gmstSeconds / SECONDS_PER_DAY2);
    angle = modulo(angle, PI2);
    if (angle < 0) angle = angle + PI2;
    return angle;
  }
  gast(mjdUt1, mjdTt) {
    return modulo(this.gmst(mjdUt1) + this.eqnEquinox(mjdTt), PI2);
  }
  poleMatrix() {
    return jatMatMul(rotation(2, -this.x_pole), rotation(1, -this.y_pole));
  }
  trueOfDate(mjdTt) {
    const p = this.precMatrix(mjdTt);
    return jatMatMul(this.nutMatrix(mjdTt), p);
  }
  /** The ECI (J2000) → ECEF matrix for the epoch. */
  eci2ecef(epoch) {
    const tod = this.trueOfDate(epoch.MJD_TT);
    const gha = rotation(3, this.gast(epoch.MJD_UT1, epoch.MJD_TT));
    return jatMatMul(jatMatMul(this.poleMatrix(), gha), tod);
  }
};

// worker/physics/model-links.ts
function isGravityField(m) {
  return typeof m.gravityAccelerationEci === "function";
}
function isMassOnBoard(m) {
  return typeof m.massOnBoard === "function";
}

// worker/models/structure/sc-structure.ts
var UNIX_J2000_MIDNIGHT = 946684800;
var SECONDS_PER_DAY3 = 86400;
var UT1_MINUS_UTC = 0;
var OSK37_GPS_MINUS_UTC = 15;
var MJD_2000 = 51544;
var MIN_DISPLACEMENT = 1e-7;
var CELESTIA_PORT = 1520;
function constantRateRk4(state, rate, dt) {
  for (let i = 0; i < 3; i++) {
    const k = rate[i];
    state[i] = state[i] + 1 / 6 * dt * (k + 2 * k + 2 * k + k);
  }
}
function unitInto(v, out) {
  const mag = Math.sqrt(0 + v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (let i = 0; i < 3; i++) out[i] = v[i] / mag;
  return out;
}
function crossInto(a, b, out) {
  const x = a[1] * b[2] - a[2] * b[1];
  const y = a[2] * b[0] - a[0] * b[2];
  const z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}
var M3 = manipulatable;
var R3 = readable;
var ScStructure = class extends defineModel({
  className: "org.opensimkit.models.structure.ScStructure",
  solver: { name: "none", maxStep: 10, minStep: 1e-3 },
  lists: ["timeStep"],
  summary: "Point-mass spacecraft in ECI: gravity + thrust along the flight path, ECEF, lat/lon/alt, attitude",
  ports: {},
  variables: {
    gravityAccel: M3.array(4, "m/s^2", "Gravity [|g|, unit vector x, y, z] in ECI, from the environment"),
    scMass: M3.double("kg", "Spacecraft mass: the whole vehicle under osk-3.7 physics, the dry mass under corrected"),
    totalMass: R3.double("kg", "Mass the thrust accelerates: scMass, plus what the bottles and tanks hold under corrected physics"),
    scVelocityECI: M3.array(3, "m/s", "Velocity in ECI"),
    scPositionECI: M3.array(3, "m", "Position in ECI"),
    tVec: M3.array(4, "N", "Thrust [magnitude, direction x, y, z in the body frame], from the engine"),
    scVelocityX: R3.double("m/s", "ECI velocity, x"),
    scVelocityY: R3.double("m/s", "ECI velocity, y"),
    scVelocityZ: R3.double("m/s", "ECI velocity, z"),
    scPositionX: R3.double("m", "ECI position, x"),
    scPositionY: R3.double("m", "ECI position, y"),
    scPositionZ: R3.double("m", "ECI position, z"),
    scVelX_ECEF: R3.double("m/s", "ECEF velocity, x"),
    scVelY_ECEF: R3.double("m/s", "ECEF velocity, y"),
    scVelZ_ECEF: R3.double("m/s", "ECEF velocity, z"),
    scPosX_ECEF: R3.double("m", "ECEF position, x"),
    scPosY_ECEF: R3.double("m", "ECEF position, y"),
    scPosZ_ECEF: R3.double("m", "ECEF position, z"),
    scPosLat: R3.double("rad", "Geodetic latitude"),
    scPosLon: R3.double("rad", "Longitude"),
    scPosAlt: R3.double("m", "Altitude above the ellipsoid"),
    celestiaTime: M3.string("Celestia time string of the step (original 3.7 visualisation)"),
    xPosition: M3.double("km", "Celestia position, x"),
    yPosition: M3.double("km", "Celestia position, y"),
    zPosition: M3.double("km", "Celestia position, z"),
    wQuat: M3.double("", "Attitude quaternion for Celestia, scalar part"),
    xQuat: M3.double("", "Attitude quaternion for Celestia, x"),
    yQuat: M3.double("", "Attitude quaternion for Celestia, y"),
    zQuat: M3.double("", "Attitude quaternion for Celestia, z"),
    visSocketNumber: M3.int("Celestia socket port of the original 3.7", CELESTIA_PORT)
  }
}) {
  /** Internal state, named as the Java fields in the traces. */
  mjdMissionTime = 0;
  thrustMag = 0;
  thrustVecECI = [0, 0, 0];
  scPositionECI_prev = [0, 0, 0];
  scVelocityECI_prev = [0, 0, 0];
  scPositionECEF = [0, 0, 0];
  scVelocityECEF = [0, 0, 0];
  scPositionLatLonAlt = [0, 0, 0];
  /** ECI→body direction cosines, body axes as columns (DCM_ECI2BODY.A). */
  DCM_ECI2BODY = zeroMat3();
  /** JAT quaternion, vector part first, scalar last. */
  quaternionInComponent = [0, 0, 0, 0];
  totalAcc = [0, 0, 0];
  /** RK4 work arrays: stage state (r, v) and the four rates of r and of v. */
  stageR = [0, 0, 0];
  stageV = [0, 0, 0];
  kr = [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]];
  kv = [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]];
  stageG = [0, 0, 0];
  thrustDir = [0, 0, 0];
  /** The model links of `corrected` physics, found at the first step among ctx.models. */
  gravityField;
  massHolders;
  /** On-board mass at the previous step [kg] (its rate makes the mass fall within a step). */
  previousTotalMass = NaN;
  /** On-board mass at the start of the step being integrated [kg]. */
  stepStartMass = NaN;
  displacement = [0, 0, 0];
  unitR = [0, 0, 0];
  xBody = [0, 0, 0];
  yBody = [0, 0, 0];
  zBody = [0, 0, 0];
  init() {
    this.mjdMissionTime = this.missionDaysSince2000();
    this.thrustMag = 0;
    this.tVec.fill(0, 0, 4);
    this.thrustVecECI.fill(0);
    this.totalMass = this.scMass;
    this.previousTotalMass = NaN;
    this.stepStartMass = NaN;
    for (let i = 0; i < 3; i++) {
      this.scPositionECI_prev[i] = this.scPositionECI[i];
      this.scVelocityECI_prev[i] = this.scVelocityECI[i];
    }
  }
  /** Days since 2000-01-01T00:00 UTC at the start of the step. */
  missionDaysSince2000() {
    return (this.ctx.time.getSimulatedMissionTimeAsDouble() - UNIX_J2000_MIDNIGHT) / SECONDS_PER_DAY3;
  }
  timeStep(time, dt) {
    const q = this.ctx.quirks;
    this.celestiaTime = this.ctx.time.getCelestiaUTCJulian2000();
    this.mjdMissionTime = this.missionDaysSince2000();
    const r = this.scPositionECI;
    const v = this.scVelocityECI;
    const g = this.gravityAccel;
    const d = this.displacement;
    for (let i = 0; i < 3; i++) d[i] = r[i] - this.scPositionECI_prev[i];
    const norm = Math.sqrt(0 + d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (let i = 0; i < 3; i++) this.thrustVecECI[i] = norm <= MIN_DISPLACEMENT ? 0 : d[i] / norm;
    this.thrustMag = this.tVec[0];
    const massRate = this.updateMass(dt);
    let inverseMass = 0;
    if (this.totalMass >= 0) inverseMass = 1 / this.totalMass;
    else this.ctx.log.warnOnce(`S/C mass is negative(${this.totalMass})!`, this.name);
    for (let i = 0; i < 3; i++) this.scVelocityECI_prev[i] = v[i];
    for (let i = 0; i < 3; i++) this.scPositionECI_prev[i] = r[i];
    if (q.structureSemiImplicitEuler) {
      const acc = this.totalAcc;
      this.thrustDirection(r, v, this.thrustDir);
      for (let i = 0; i < 3; i++) {
        acc[i] = this.thrustMag === 0 ? g[i + 1] * g[0] : g[i + 1] * g[0] + this.thrustDir[i] * this.thrustMag * inverseMass;
      }
      constantRateRk4(v, acc, dt);
      constantRateRk4(r, v, dt);
    } else {
      this.rk4Step(time, dt, massRate);
    }
    this.publishState(q.ecefFromStartOfStepTime ? this.mjdMissionTime : this.mjdMissionTime + dt / SECONDS_PER_DAY3);
    this.updateAttitude();
    return STEP_OK;
  }
  /** Under `corrected` (`quirks.firstStepFromUnsetState`) the first row shows the starting mass, position and attitude. */
  start() {
    if (this.ctx.quirks.firstStepFromUnsetState) return;
    this.updateMass(0);
    this.publishState(this.missionDaysSince2000());
    this.updateAttitude();
  }
  /** The state in ECEF at `jd2000` (days since 2000-01-01T00:00 UTC), by Zeile's conversion. */
  toEcef(jd2000) {
    const q = this.ctx.quirks;
    const pi = q.truncatedPi ? void 0 : Math.PI;
    const apparent = !q.ecefByMeanSiderealTime;
    const gpsMinusUtc = q.ttMinusTaiTypo ? OSK37_GPS_MINUS_UTC : taiMinusUtc(MJD_2000 + jd2000, q.leapSecondTable1999) - TAI_MINUS_GPS;
    const options = q.ttMinusTaiTypo ? { pi, apparent } : { ttMinusTai: TT_MINUS_TAI, pi, apparent };
    zeileEciToEcef(jd2000, UT1_MINUS_UTC, gpsMinusUtc, this.scPositionECI, this.scVelocityECI, this.scPositionECEF, this.scVelocityECEF, options);
  }
  /**
   * totalMass at the end of this step, and its rate [kg/s] over the step: under `corrected` the
   * dry mass (scMass) plus what every MassOnBoard model (bottles, tank) holds now. The tank and
   * bottles have already taken this step (their names sort first), so the step starts from the
   * mass of the last call (`stepStartMass`).
   */
  updateMass(dt) {
    if (this.ctx.quirks.structureMassConstant) {
      this.totalMass = this.scMass;
      this.stepStartMass = this.scMass;
      return 0;
    }
    this.massHolders ??= this.ctx.models.filter(isMassOnBoard);
    let m = this.scMass;
    for (const h of this.massHolders) m += h.massOnBoard();
    const known = !Number.isNaN(this.previousTotalMass) && dt > 0;
    this.stepStartMass = known ? this.previousTotalMass : m;
    this.previousTotalMass = m;
    this.totalMass = m;
    return known ? (m - this.stepStartMass) / dt : 0;
  }
  /**
   * Unit thrust direction in ECI: OSK 3.7's displacement direction, or the engine's thrust
   * vector tVec[1..3] taken in the body frame that updateAttitude defines (x along v, y = x × r̂,
   * z = x × y), i.e. along the velocity for the engine's [F, 1, 0, 0].
   */
  thrustDirection(r, v, out) {
    if (this.ctx.quirks.thrustAlongDisplacement) {
      for (let i = 0; i < 3; i++) out[i] = this.thrustVecECI[i];
      return out;
    }
    const t = this.tVec;
    const tn = Math.hypot(t[1], t[2], t[3]);
    const x = unitInto(v, this.xBody);
    const y = unitInto(crossInto(x, unitInto(r, this.unitR), this.yBody), this.yBody);
    const z = unitInto(crossInto(x, y, this.zBody), this.zBody);
    for (let i = 0; i < 3; i++) out[i] = tn > 0 ? (t[1] * x[i] + t[2] * y[i] + t[3] * z[i]) / tn : 0;
    for (let i = 0; i < 3; i++) this.thrustVecECI[i] = out[i];
    return out;
  }
  /** Acceleration at a stage: gravity of the linked field (or the subscribed one) plus F/m along the thrust direction. */
  stageAcceleration(r, v, t, mass, out) {
    this.gravityField ??= this.ctx.models.find(isGravityField) ?? null;
    const g = this.gravityField ? this.gravityField.gravityAccelerationEci(r, t, this.stageG) : this.subscribedGravity(this.stageG);
    const f = this.thrustMag === 0 || !(mass > 0) ? 0 : this.thrustMag / mass;
    const dir = f === 0 ? null : this.thrustDirection(r, v, this.thrustDir);
    for (let i = 0; i < 3; i++) out[i] = g[i] + (dir ? dir[i] * f : 0);
  }
  subscribedGravity(out) {
    const g = this.gravityAccel;
    for (let i = 0; i < 3; i++) out[i] = g[i + 1] * g[0];
    return out;
  }
  /** Classical 4th-order Runge-Kutta over the step (manual §11.13), thrust held, mass falling at its last rate. */
  rk4Step(time, dt, massRate) {
    const r = this.scPositionECI;
    const v = this.scVelocityECI;
    const { stageR: sr, stageV: sv, kr, kv } = this;
    const m0 = this.stepStartMass;
    const fractions = [0, 0.5, 0.5, 1];
    for (let s = 0; s < 4; s++) {
      const h = fractions[s] * dt;
      for (let i = 0; i < 3; i++) {
        sr[i] = s === 0 ? r[i] : r[i] + h * kr[s - 1][i];
        sv[i] = s === 0 ? v[i] : v[i] + h * kv[s - 1][i];
      }
      for (let i = 0; i < 3; i++) kr[s][i] = sv[i];
      this.stageAcceleration(sr, sv, time + h, m0 + massRate * h, kv[s]);
    }
    for (let i = 0; i < 3; i++) {
      r[i] = r[i] + dt / 6 * (kr[0][i] + 2 * kr[1][i] + 2 * kr[2][i] + kr[3][i]);
      v[i] = v[i] + dt / 6 * (kv[0][i] + 2 * kv[1][i] + 2 * kv[2][i] + kv[3][i]);
    }
  }
  publishState(jd2000) {
    this.toEcef(jd2000);
    const r = this.scPositionECI;
    const v = this.scVelocityECI;
    const re = this.scPositionECEF;
    const ve = this.scVelocityECEF;
    this.scVelocityX = v[0];
    this.scVelocityY = v[1];
    this.scVelocityZ = v[2];
    this.scPositionX = r[0];
    this.scPositionY = r[1];
    this.scPositionZ = r[2];
    this.scPosX_ECEF = re[0];
    this.scPosY_ECEF = re[1];
    this.scPosZ_ECEF = re[2];
    this.scVelX_ECEF = ve[0];
    this.scVelY_ECEF = ve[1];
    this.scVelZ_ECEF = ve[2];
    const lla = bowringLatLonAlt(re[0], re[1], re[2], this.scPositionLatLonAlt, this.ctx.quirks.truncatedEccentricity ? OSK37_WGS84_E : WGS84_E);
    this.scPosLat = lla[0];
    this.scPosLon = lla[1];
    this.scPosAlt = lla[2];
  }
  /**
   * Body x along v, y = x × r̂, z = x × y (nadir for a circular orbit); the DCM has them as
   * columns and becomes a JAT quaternion (no branch for trace ≤ −1, as in JAT).
   */
  updateAttitude() {
    const x = unitInto(this.scVelocityECI, this.xBody);
    const rHat = unitInto(this.scPositionECI, this.unitR);
    const y = unitInto(crossInto(x, rHat, this.yBody), this.yBody);
    const z = unitInto(crossInto(x, y, this.zBody), this.zBody);
    const m = this.DCM_ECI2BODY;
    for (let i = 0; i < 3; i++) {
      m[i][0] = x[i];
      m[i][1] = y[i];
      m[i][2] = z[i];
    }
    const q = this.quaternionInComponent;
    q[3] = 0.5 * Math.sqrt(1 + m[0][0] + m[1][1] + m[2][2]);
    const four = 4 * q[3];
    q[0] = (m[2][1] - m[1][2]) / four;
    q[1] = (m[0][2] - m[2][0]) / four;
    q[2] = (m[1][0] - m[0][1]) / four;
    this.xPosition = this.scPositionECI[0] / 1e3;
    this.yPosition = this.scPositionECI[1] / 1e3;
    this.zPosition = this.scPositionECI[2] / 1e3;
    this.wQuat = q[3];
    this.xQuat = q[0];
    this.yQuat = q[1];
    this.zQuat = q[2];
  }
};

// worker/data/jgm3-grv.ts
var JGM3_GRV = `stk.v.4.0

Model			JGM-03
Degree			70
Order			70
Gm 		 		3.98600441500e+14
RefDistance		6378136.300000
Normalized 		Yes
IncludesPermTide        Yes	

Begin LoveNumbers
2 0 0.30190 0.0
End LoveNumbers
#
# Note: The gravitational parameter and reference distance defined
# within this file are only used in gravity field calculations,
# they are not applied to the central body
#

BEGIN Coefficients
  2  0      -4.8416537488647e-04     0.0000000000000e+00
  3  0       9.5717059088800e-07     0.0000000000000e+00
  4  0       5.3977706835730e-07     0.0000000000000e+00
  5  0       6.8658987986543e-08     0.0000000000000e+00
  6  0      -1.4967156178604e-07     0.0000000000000e+00
  7  0       9.0722941643232e-08     0.0000000000000e+00
  8  0       4.9118003174734e-08     0.0000000000000e+00
  9  0       2.7385060950085e-08     0.0000000000000e+00
 10  0       5.4130445738812e-08     0.0000000000000e+00
 11  0      -5.0161314595688e-08     0.0000000000000e+00
 12  0       3.6382340623690e-08     0.0000000000000e+00
 13  0       3.9946428731683e-08     0.0000000000000e+00
 14  0      -2.1803861547203e-08     0.0000000000000e+00
 15  0       3.1659510926189e-09     0.0000000000000e+00
 16  0      -5.4302320884432e-09     0.0000000000000e+00
 17  0       1.8108375059805e-08     0.0000000000000e+00
 18  0       7.2691846007246e-09     0.0000000000000e+00
 19  0      -3.5185503098098e-09     0.0000000000000e+00
 20  0       1.8789986549777e-08     0.0000000000000e+00
 21  0       7.5099342826721e-09     0.0000000000000e+00
 22  0      -1.1260154141176e-08     0.0000000000000e+00
 23  0      -2.2915410416650e-08     0.0000000000000e+00
 24  0      -6.0979289354851e-10     0.0000000000000e+00
 25  0       4.8446261111580e-09     0.0000000000000e+00
 26  0       7.9668050656844e-09     0.0000000000000e+00
 27  0       3.3674814337740e-09     0.0000000000000e+00
 28  0      -8.1536193456106e-09     0.0000000000000e+00
 29  0      -1.9679432901413e-09     0.0000000000000e+00
 30  0       1.3237996046511e-08     0.0000000000000e+00
 31  0       5.6361673559094e-09     0.0000000000000e+00
 32  0      -2.5747732985187e-09     0.0000000000000e+00
 33  0      -8.1117166856879e-10     0.0000000000000e+00
 34  0      -8.2907259735236e-09     0.0000000000000e+00
 35  0       6.8544469188522e-09     0.0000000000000e+00
 36  0      -5.0519048636742e-09     0.0000000000000e+00
 37  0      -6.8757998860101e-09     0.0000000000000e+00
 38  0      -9.3774154796589e-09     0.0000000000000e+00
 39  0       1.0137302292709e-09     0.0000000000000e+00
 40  0      -3.8208859642553e-09     0.0000000000000e+00
 41  0      -9.5336583373610e-10     0.0000000000000e+00
 42  0       2.4373493884028e-10     0.0000000000000e+00
 43  0       6.4209676586649e-09     0.0000000000000e+00
 44  0       3.4007068998286e-09     0.0000000000000e+00
 45  0      -4.6157846187735e-09     0.0000000000000e+00
 46  0       2.2604862340254e-09     0.0000000000000e+00
 47  0      -1.7659810223084e-10     0.0000000000000e+00
 48  0       8.8202849431358e-09     0.0000000000000e+00
 49  0      -9.9562444838791e-10     0.0000000000000e+00
 50  0      -1.2978107427335e-09     0.0000000000000e+00
 51  0      -7.2304223474566e-09     0.0000000000000e+00
 52  0       3.0411688656171e-09     0.0000000000000e+00
 53  0       4.9986841377573e-09     0.0000000000000e+00
 54  0       1.7587217493050e-09     0.0000000000000e+00
 55  0       2.2909695993707e-09     0.0000000000000e+00
 56  0      -2.9640496660681e-09     0.0000000000000e+00
 57  0      -2.0770986739478e-09     0.0000000000000e+00
 58  0      -4.5497425870823e-09     0.0000000000000e+00
 59  0       2.1960859192069e-10     0.0000000000000e+00
 60  0      -4.1913363275081e-09     0.0000000000000e+00
 61  0       8.4896600888567e-10     0.0000000000000e+00
 62  0       7.1009426842235e-10     0.0000000000000e+00
 63  0      -2.4283127757502e-09     0.0000000000000e+00
 64  0      -2.9650692561341e-09     0.0000000000000e+00
 65  0      -1.5579991138002e-11     0.0000000000000e+00
 66  0      -1.1136824929711e-09     0.0000000000000e+00
 67  0      -2.2913189837158e-11     0.0000000000000e+00
 68  0       4.6031263143411e-10     0.0000000000000e+00
 69  0       1.3897490392781e-09     0.0000000000000e+00
 70  0      -1.0928228581520e-09     0.0000000000000e+00
  2  1      -1.8698764000000e-10     1.1952801000000e-09
  2  2       2.4392607486563e-06    -1.4002663975880e-06
  3  1       2.0301372055530e-06     2.4813079825561e-07
  3  2       9.0470634127291e-07    -6.1892284647849e-07
  3  3       7.2114493982309e-07     1.4142039847354e-06
  4  1      -5.3624355429851e-07    -4.7377237061597e-07
  4  2       3.5067015645938e-07     6.6257134594268e-07
  4  3       9.9086890577441e-07    -2.0098735484731e-07
  4  4      -1.8848136742527e-07     3.0884803690355e-07
  5  1      -6.2727369697705e-08    -9.4194632134383e-08
  5  2       6.5245910276353e-07    -3.2333435244435e-07
  5  3      -4.5183704808780e-07    -2.1495419346421e-07
  5  4      -2.9512339302196e-07     4.9741427230934e-08
  5  5       1.7483157769990e-07    -6.6939293724911e-07
  6  1      -7.6103580407274e-08     2.6899818932629e-08
  6  2       4.8327472124892e-08    -3.7381591944355e-07
  6  3       5.7020965757974e-08     8.8894738008251e-09
  6  4      -8.6228032619800e-08    -4.7140511232148e-07
  6  5      -2.6711227171966e-07    -5.3641016466390e-07
  6  6       9.5016518338557e-09    -2.3726147889522e-07
  7  1       2.8028652203689e-07     9.4777317813313e-08
  7  2       3.2976022742410e-07     9.3193696831045e-08
  7  3       2.5050152675038e-07    -2.1732010845254e-07
  7  4      -2.7554096307403e-07    -1.2414151248516e-07
  7  5       1.6440038146411e-09     1.8075335233506e-08
  7  6      -3.5884263307918e-07     1.5177808443426e-07
  7  7       1.3795170564076e-09     2.4128594080773e-08
  8  1       2.3333751687204e-08     5.8499274939368e-08
  8  2       8.0070663931587e-08     6.5518559097464e-08
  8  3      -1.9251764331400e-08    -8.6285836534248e-08
  8  4      -2.4435806439297e-07     6.9857074850431e-08
  8  5      -2.5498410010257e-08     8.9090297494640e-08
  8  6      -6.5859353864388e-08     3.0892064157956e-07
  8  7       6.7262701848734e-08     7.4813196768710e-08
  8  8      -1.2397061395498e-07     1.2044100668766e-07
  9  1       1.4223025892714e-07     2.1909618349376e-08
  9  2       2.2620642355843e-08    -3.2174984962166e-08
  9  3      -1.6106427897243e-07    -7.4545464061438e-08
  9  4      -8.2017366877872e-09     2.0068093286841e-08
  9  5      -1.6325061515924e-08    -5.4271473247992e-08
  9  6       6.2833186922410e-08     2.2267731094919e-07
  9  7      -1.1815885217629e-07    -9.6899385839989e-08
  9  8       1.8798426954722e-07    -3.0154440657902e-09
  9  9      -4.7724821923178e-08     9.6585577630797e-08
 10  1       8.3758832332671e-08    -1.3155406539843e-07
 10  2      -9.3557925682843e-08    -5.1415890584901e-08
 10  3      -7.1967367073644e-09    -1.5417988118535e-07
 10  4      -8.4335352395338e-08    -7.8485346171790e-08
 10  5      -4.9519740818054e-08    -5.0292693577921e-08
 10  6      -3.7418833736693e-08    -7.9464218274958e-08
 10  7       8.2084062520783e-09    -3.1491358401092e-09
 10  8       4.0467841871077e-08    -9.1916682734371e-08
 10  9       1.2540250252277e-07    -3.7736477753688e-08
 10 10       1.0038233131398e-07    -2.3809404447193e-08
 11  1       1.6107077738720e-08    -2.7892152840701e-08
 11  2       1.8429795461053e-08    -9.8452117204370e-08
 11  3      -3.0560698007455e-08    -1.4880309051227e-07
 11  4      -4.0024107782339e-08    -6.3596530213449e-08
 11  5       3.7435874567708e-08     4.9828631680041e-08
 11  6      -1.4607814055515e-09     3.4173161230373e-08
 11  7       4.7061824740183e-09    -8.9777235057051e-08
 11  8      -6.1406031069251e-09     2.4572254505200e-08
 11  9      -3.1455516227675e-08     4.2040713688155e-08
 11 10      -5.2129308588537e-08    -1.8302278002235e-08
 11 11       4.6226945974065e-08    -6.9592513786019e-08
 12  1      -5.4191701336309e-08    -4.2011775767675e-08
 12  2       1.3985738460573e-08     3.1047769644313e-08
 12  3       3.8978520777770e-08     2.4576580959940e-08
 12  4      -6.8419698187080e-08     2.9543256059344e-09
 12  5       3.1107075527266e-08     7.6387883124312e-09
 12  6       3.3244194680361e-09     3.9368833484484e-08
 12  7      -1.8603106541747e-08     3.5570829249166e-08
 12  8      -2.5702477402668e-08     1.6666794464624e-08
 12  9       4.1793077711655e-08     2.5324579908954e-08
 12 10      -6.1693847120949e-09     3.0986262918955e-08
 12 11       1.1320827288384e-08    -6.3442255448454e-09
 12 12      -2.3492752269341e-09    -1.0959426553406e-08
 13  1      -5.2966868261361e-08     3.9876816447422e-08
 13  2       5.6039125275397e-08    -6.2699341300935e-08
 13  3      -2.1817131948590e-08     9.8208999077455e-08
 13  4      -1.4709372441845e-09    -1.2613848786464e-08
 13  5       5.8253125415417e-08     6.5845648968111e-08
 13  6      -3.5311988740442e-08    -6.0583315297552e-09
 13  7       2.7063649200290e-09    -7.7110578914500e-09
 13  8      -9.8871787586478e-09    -9.7289371617499e-09
 13  9       2.4753630054781e-08     4.5359257720667e-08
 13 10       4.0892147458611e-08    -3.7098943421354e-08
 13 11      -4.4739074565513e-08    -4.8328920607274e-09
 13 12      -3.1410021346477e-08     8.8106349374406e-08
 13 13      -6.1211341074230e-08     6.8408785690868e-08
 14  1      -1.9023751941501e-08     2.7471826062722e-08
 14  2      -3.6978966062445e-08    -2.9891074898391e-09
 14  3       3.6809435839364e-08     2.0313404379978e-08
 14  4       1.7120660369001e-09    -2.0688044000643e-08
 14  5       2.9899462450133e-08    -1.6857910838411e-08
 14  6      -1.9400981730092e-08     2.4129594129965e-09
 14  7       3.6851132631493e-08    -4.2223645889740e-09
 14  8      -3.4866852918353e-08    -1.4888414788683e-08
 14  9       3.2376638778215e-08     2.8698212550741e-08
 14 10       3.8838489462067e-08    -1.4646502936917e-09
 14 11       1.5356539462914e-08    -3.9038503109732e-08
 14 12       8.5046646166088e-09    -3.0921727740280e-08
 14 13       3.2166747135071e-08     4.5200081199389e-08
 14 14      -5.1783436366944e-08    -5.0135706089731e-09
 15  1       1.2019048467803e-08     8.1732671079927e-09
 15  2      -2.1746272853228e-08    -3.1733039621956e-08
 15  3       5.2403064668802e-08     1.5159862310361e-08
 15  4      -4.2162691446070e-08     7.8270996909884e-09
 15  5       1.3450895846697e-08     8.9823349629886e-09
 15  6       3.3463386220823e-08    -3.7752532132562e-08
 15  7       5.9912701354866e-08     6.0561923271514e-09
 15  8      -3.1989552416364e-08     2.2270913883120e-08
 15  9       1.3026722024257e-08     3.7876413704166e-08
 15 10       1.0311330752350e-08     1.4956329195217e-08
 15 11      -9.5174491849600e-10     1.8716336667474e-08
 15 12      -3.2728991604536e-08     1.5719776528914e-08
 15 13      -2.8288960926564e-08    -4.2943958526004e-09
 15 14       5.3044811279796e-09    -2.4442484622690e-08
 15 15      -1.9227532557760e-08    -4.7043717740296e-09
 16  1       2.7533499349817e-08     3.3708199043727e-08
 16  2      -2.2395294006315e-08     2.6206613354644e-08
 16  3      -3.5100789004467e-08    -2.3241519967982e-08
 16  4       4.1218976739860e-08     4.6056696976601e-08
 16  5      -1.3495263575727e-08    -1.6788507060889e-09
 16  6       1.4321054650520e-08    -3.4445359251626e-08
 16  7      -7.8129662206869e-09    -8.5101432520645e-09
 16  8      -2.1537842269728e-08     5.2475750400288e-09
 16  9      -2.2776715289243e-08    -3.8923887453334e-08
 16 10      -1.2128710021123e-08     1.2064635993103e-08
 16 11       1.9265835183290e-08    -2.9747575202741e-09
 16 12       1.9697742559399e-08     6.9145092797783e-09
 16 13       1.3837330189163e-08     9.9393104764339e-10
 16 14      -1.9125929084628e-08    -3.8860160731499e-08
 16 15      -1.4460511250623e-08    -3.2699102984228e-08
 16 16      -3.7529424659874e-08     3.5911038341162e-09
 17  1      -2.6388862396409e-08    -2.9852855753504e-08
 17  2      -1.7378596994668e-08     9.1967492974033e-09
 17  3       7.4225615337830e-09     8.1946523724251e-09
 17  4       7.5202561280798e-09     2.3381994870984e-08
 17  5      -1.7058052594159e-08     5.3532065621805e-09
 17  6      -1.3466610011002e-08    -2.8274837436151e-08
 17  7       2.4011119637881e-08    -5.8835543868363e-09
 17  8       3.7624561866834e-08     3.7609560359427e-09
 17  9       3.2904899760425e-09    -2.8585766401852e-08
 17 10      -4.3040778296981e-09     1.8038443987682e-08
 17 11      -1.5725519114554e-08     1.1020868227887e-08
 17 12       2.8689128789402e-08     2.0744069700771e-08
 17 13       1.6603066738893e-08     2.0304808678395e-08
 17 14      -1.4060794103232e-08     1.1375705343040e-08
 17 15       5.3318558273089e-09     5.3871007251714e-09
 17 16      -3.0061016811586e-08     3.7240886096084e-09
 17 17      -3.4064108542158e-08    -1.9733214905988e-08
 18  1       4.2100167037216e-09    -3.9075893145582e-08
 18  2       1.2828248866347e-08     1.3586359979031e-08
 18  3      -3.7596675909359e-09    -3.1090562993624e-09
 18  4       5.3092291040775e-08     1.4596998830727e-09
 18  5       7.3144220359351e-09     2.4650351136750e-08
 18  6       1.3377839989187e-08    -1.5660996065894e-08
 18  7       6.5285877114871e-09     6.2802630165493e-09
 18  8       3.1066116434825e-08     2.4701340656902e-09
 18  9      -1.9183123559344e-08     3.6144387200323e-08
 18 10       5.5661560255618e-09    -4.5953868313856e-09
 18 11      -7.6424753587140e-09     2.1171513660315e-09
 18 12      -2.9603019974536e-08    -1.6192464661794e-08
 18 13      -6.3799330347466e-09    -3.4979730312351e-08
 18 14      -8.0028321553151e-09    -1.3078375035713e-08
 18 15      -4.0535566922307e-08    -2.0249426822391e-08
 18 16       1.0670913840544e-08     6.9654369110866e-09
 18 17       3.6003191941618e-09     4.5103760547938e-09
 18 18       2.6206060973410e-09    -1.0810058406326e-08
 19  1      -6.9675014448630e-09     1.5804850737353e-10
 19  2       3.1435051572210e-08    -4.3295479774308e-09
 19  3      -9.8999933204207e-09    -9.8821208438535e-10
 19  4       1.5826786807335e-08    -5.6619376893577e-09
 19  5       1.2058223792869e-08     2.7204444064611e-08
 19  6      -2.3850062007699e-09     1.7951659591478e-08
 19  7       7.3677859122170e-09    -8.6648481719498e-09
 19  8       3.1052189073581e-08    -1.0462608847168e-08
 19  9       3.0304661637596e-09     6.4515566536913e-09
 19 10      -3.3377489589393e-08    -7.0901793078301e-09
 19 11       1.6080720197723e-08     1.1000317328808e-08
 19 12      -2.9886557263191e-09     9.3096798788415e-09
 19 13      -7.4465515090790e-09    -2.8398303854051e-08
 19 14      -4.5294320737346e-09    -1.3113452689000e-08
 19 15      -1.7838458615368e-08    -1.4105916172496e-08
 19 16      -2.1421212413032e-08    -6.9574508679338e-09
 19 17       2.9105753067619e-08    -1.5152537147995e-08
 19 18       3.4714340290441e-08    -9.4385774554964e-09
 19 19      -2.3708581999978e-09     4.7796091478955e-09
 20  1       8.3477675011261e-09     6.2445294169285e-09
 20  2       2.0030448029487e-08     1.4884470088576e-08
 20  3      -5.9349949066768e-09     3.5571151171055e-08
 20  4       5.4571747234651e-09    -2.2410101198270e-08
 20  5      -1.1452318388930e-08    -6.9350775864877e-09
 20  6       1.1565401097341e-08    -4.2341732002092e-10
 20  7      -2.0301510228149e-08    -1.2995889226393e-10
 20  8       4.9222031305630e-09     4.0671618436594e-09
 20  9       1.8043912553397e-08    -5.8648713867232e-09
 20 10      -3.2549034672400e-08    -5.7601831992074e-09
 20 11       1.4562762720820e-08    -1.8929751298295e-08
 20 12      -6.4092154083751e-09     1.8154220942612e-08
 20 13       2.7323490539213e-08     7.0325129662091e-09
 20 14       1.1894377026580e-08    -1.4472233857738e-08
 20 15      -2.5832737678316e-08    -7.6580241490690e-10
 20 16      -1.2063704641516e-08     3.3001883992357e-10
 20 17       4.4347248372820e-09    -1.3703405459961e-08
 20 18       1.4916632182652e-08    -9.8369291535446e-10
 20 19      -2.9626245297233e-09     1.0959649647533e-08
 20 20       4.0445840955309e-09    -1.2346618337924e-08
 21  1      -1.5793369323236e-08     2.6704069992074e-08
 21  2      -3.3245877361831e-09     5.8606293742943e-09
 21  3       2.0222891233112e-08     2.1930853411525e-08
 21  4      -6.5942411726939e-09     1.7756548434820e-08
 21  5       1.8657302332302e-09     5.5169222110315e-10
 21  6      -1.4421895752498e-08     5.2907953344121e-10
 21  7      -9.2679994521799e-09     4.2191598101815e-09
 21  8      -1.7602028190735e-08     3.4558984706665e-09
 21  9       1.6405328119595e-08     9.8955390888905e-09
 21 10      -1.1542129440771e-08    -1.1025422374992e-09
 21 11       7.6647671609072e-09    -3.5957808134881e-08
 21 12      -3.2623154680429e-09     1.5172449482879e-08
 21 13      -1.9232677825434e-08     1.3391193147344e-08
 21 14       2.0332106488591e-08     7.5260462578827e-09
 21 15       1.7553008626712e-08     1.0563883206356e-08
 21 16       7.8476380159735e-09    -6.6327608395505e-09
 21 17      -6.7123837835430e-09    -7.4923674582460e-09
 21 18       2.5827695237218e-08    -1.0983671659503e-08
 21 19      -2.7130006324845e-08     1.6527238895512e-08
 21 20      -2.6779067536330e-08     1.6255603038664e-08
 21 21       8.4196029209392e-09    -3.7178328777755e-09
 22  1       1.3704896193709e-08    -2.4330765188997e-09
 22  2      -2.4458430194091e-08    -9.5327726353056e-10
 22  3       1.0511440801714e-08     1.1853661025594e-08
 22  4      -5.5452232200804e-09     1.7524087915410e-08
 22  5      -1.3444237455046e-09     5.9764366830689e-10
 22  6       9.6182270622120e-09    -9.1913869243785e-09
 22  7       1.5123821873700e-08     4.6125628226115e-09
 22  8      -2.4494709615173e-08     3.0410157133250e-09
 22  9       6.3165093154411e-09     9.5015625601336e-09
 22 10       5.9509375644871e-09     2.4975931822099e-08
 22 11      -4.5866348440542e-09    -1.7142844988668e-08
 22 12       2.5810747882613e-09    -7.7107493163027e-09
 22 13      -1.7178041680903e-08     1.9736948646702e-08
 22 14       1.1261091356710e-08     7.8117504680555e-09
 22 15       2.5852722809390e-08     4.8321766344499e-09
 22 16       3.4820560227318e-10    -6.8804616167307e-09
 22 17       8.6301468722524e-09    -1.4522429913261e-08
 22 18       1.0053708341432e-08    -1.6160498765156e-08
 22 19       1.3650487927469e-08    -3.6088499852360e-09
 22 20      -1.6749578293768e-08     2.0035266683195e-08
 22 21      -2.4906453713860e-08     2.3817146974329e-08
 22 22      -9.5485413612802e-09     2.3764920587597e-09
 23  1       1.0272228305627e-08     1.6968565178394e-08
 23  2      -1.3594280346192e-08    -5.7023295493209e-09
 23  3      -2.3980389481580e-08    -1.6773873382483e-08
 23  4      -2.2540577378585e-08     7.1579196850686e-09
 23  5       2.0459105380564e-10    -1.0667258218139e-09
 23  6      -1.3430695318976e-08     1.5784388642194e-08
 23  7      -5.1465994318315e-09    -3.6524214640507e-09
 23  8       5.0435288436467e-09    -1.5714017957621e-09
 23  9       5.8513154440666e-11    -1.4470791672337e-08
 23 10       1.4694337911055e-08    -2.6516367367204e-09
 23 11       9.0958992086146e-09     1.5758857879458e-08
 23 12       1.6499138918586e-08    -1.2764707734146e-08
 23 13      -1.1387456105919e-08    -5.0813717249912e-09
 23 14       7.7206442767770e-09    -2.4459618641430e-09
 23 15       1.8311182628228e-08    -3.4757209195407e-09
 23 16       6.2000896276912e-09     1.1478871878262e-08
 23 17      -5.5448359999924e-09    -1.2674283753636e-08
 23 18       8.0908443931697e-09    -1.4193373870944e-08
 23 19      -5.2983966558538e-09     1.0865800552561e-08
 23 20       8.1722096495492e-09    -5.6274418533812e-09
 23 21       1.5561960728440e-08     1.1660144072345e-08
 23 22      -1.7649156824356e-08     4.7565750301428e-09
 23 23       3.2823973744796e-09    -1.0717805466061e-08
 24  1      -2.6208557587964e-09    -3.3021938487415e-09
 24  2       1.3353691866587e-10     1.5108248067048e-08
 24  3      -3.2856980518706e-09    -8.8503719139645e-09
 24  4       7.4030991998381e-09     4.9559561961727e-09
 24  5      -5.3518294713871e-09    -2.0858335503167e-08
 24  6       2.9859646849195e-09     3.2963262860650e-09
 24  7      -5.0624474015568e-09     4.1133251867284e-09
 24  8       1.5626834739559e-08    -4.6031898574398e-09
 24  9      -1.0842030216491e-08    -1.8478632935485e-08
 24 10       9.4827677934773e-09     1.8011475330993e-08
 24 11       1.3084451595420e-08     1.8100412052039e-08
 24 12       1.2013632260283e-08    -5.5656064819782e-09
 24 13      -2.9733711965835e-09     3.2383711620808e-09
 24 14      -1.9587263198542e-08    -1.8140604801970e-09
 24 15       6.5444376105694e-09    -1.5979661789579e-08
 24 16       8.9726248006568e-09     3.0762047506184e-09
 24 17      -1.2355729545797e-08    -5.7883859264444e-09
 24 18      -7.6580950948876e-10    -1.0058957421373e-08
 24 19      -4.1692549219794e-09    -8.2191698051737e-09
 24 20      -5.0871664470950e-09     8.8559964396603e-09
 24 21       5.9994220992040e-09     1.3166551206522e-08
 24 22       3.5252786357256e-09    -3.5473519456159e-09
 24 23      -6.5810563186159e-09    -8.2727353562733e-09
 24 24       1.1884904255655e-08    -4.3292544777121e-09
 25  1       6.9908838225413e-09    -1.0457390202869e-08
 25  2       1.9065994254812e-08     8.6180685038588e-09
 25  3      -1.0440128516816e-08    -1.5085480734816e-08
 25  4       9.1702953479727e-09    -4.0160947911970e-10
 25  5      -8.6200462621891e-09    -2.8370859971197e-09
 25  6       1.9009762740435e-08    -6.9293332326390e-11
 25  7       8.6767736016445e-09    -6.7997934659975e-09
 25  8       5.9822581400829e-09     2.1781435804548e-09
 25  9      -2.8776775389106e-08     2.1546614630350e-08
 25 10       9.7229423259151e-09    -3.5168995896667e-09
 25 11       2.2434769450610e-09     9.1960892772679e-09
 25 12      -9.5570941840152e-09     1.2013536705990e-08
 25 13       7.5398746633187e-09    -1.2496250419013e-08
 25 14      -2.0594285038397e-08     6.9920895646480e-09
 25 15      -4.5037966422623e-09    -7.3707854502949e-09
 25 16       8.2287071721393e-10    -1.3113858287562e-08
 25 17      -1.5207899464247e-08    -3.1440781249249e-09
 25 18       7.8518860211020e-10    -1.5383477704333e-08
 25 19       7.8021328804546e-09     9.5977692164066e-09
 25 20      -7.4240483883294e-09    -2.3830790279443e-10
 25 21       1.1091277967604e-08     7.5751887883141e-09
 25 22      -1.3529950043519e-08     3.7078851847335e-09
 25 23       8.2020686338807e-09    -1.2005170367708e-08
 25 24       3.8222799121390e-09    -8.1802916628033e-09
 25 25       1.0662335533246e-08     4.1328160918597e-09
 26  1      -1.1349516027255e-09    -5.9455295830780e-09
 26  2      -2.1374950945601e-09     1.2368417842945e-08
 26  3       1.1326265800164e-08     1.6390142394549e-09
 26  4       1.7565561265100e-08    -1.7315924381657e-08
 26  5       1.1239606864918e-08     8.7547521854520e-09
 26  6       1.1239627166215e-08    -9.9039339820521e-09
 26  7      -2.7423899862952e-09     3.9373506691121e-09
 26  8       4.9405733816455e-09     2.1543285815012e-09
 26  9      -1.1594081409921e-08     1.8258941937182e-09
 26 10      -1.3437143450385e-08    -3.5816599106290e-09
 26 11      -1.9365422451287e-09     8.7504298172395e-10
 26 12      -1.7440957501876e-08     1.5814527036906e-09
 26 13       6.4541199801067e-10     1.2656790774455e-09
 26 14       8.3332857555271e-09     7.1849430909272e-09
 26 15      -1.3743095340068e-08     8.2709342970613e-09
 26 16       1.4834117413411e-09    -6.1563696780709e-09
 26 17      -1.1968264149704e-08     7.9436871897340e-09
 26 18      -1.3277081649765e-08     5.1285415291151e-09
 26 19      -1.9831899887786e-09     3.3547872066428e-09
 26 20       6.4813242699547e-09    -1.1875576835964e-08
 26 21      -8.8193286430426e-09     1.9134139107379e-09
 26 22       1.1390192795441e-08     7.0312379385461e-09
 26 23       1.1200189196204e-09     1.1472111443623e-08
 26 24       8.6042732069470e-09     1.4608699606889e-08
 26 25       3.3576685563241e-09    -1.1701216722601e-09
 26 26       3.6484424561876e-10     2.0791248474973e-09
 27  1       5.1622614653031e-09    -9.1497969084306e-10
 27  2       5.0250539708252e-09     7.4101094113613e-10
 27  3       3.6095256012403e-09     7.9875390157998e-09
 27  4       7.2812216090692e-10     9.1031191471560e-09
 27  5       1.4462725424693e-08     1.5100128620348e-08
 27  6       1.2953768067109e-09     8.4355619318482e-09
 27  7      -1.2878427410962e-08    -3.7432246228611e-09
 27  8      -1.2100624605526e-08    -1.0888070847524e-08
 27  9       1.8330553318882e-09     1.2022781966496e-08
 27 10      -1.3914995355421e-08    -8.5840578389686e-10
 27 11       4.7068008216097e-09    -8.6024012645224e-09
 27 12      -7.8135548093762e-09     5.7858636466147e-10
 27 13      -3.9152423637643e-09    -4.7747757695090e-09
 27 14       1.7980934713056e-08     1.0121540662009e-08
 27 15      -2.2625031837594e-09     1.9613853361875e-09
 27 16       3.6327842098444e-09     3.7344487321837e-09
 27 17       3.5954383850504e-09     6.1230363985142e-10
 27 18      -2.7012759548383e-09     8.7143426268181e-09
 27 19      -2.0488129522835e-10    -2.9015373550195e-09
 27 20      -1.1409517450893e-09     3.9607445817792e-09
 27 21       4.9116677702759e-09    -6.5173452402636e-09
 27 22      -5.4421868907910e-09     3.6204337200933e-09
 27 23      -5.0488878289115e-09    -1.0243583730957e-08
 27 24       9.0569757691744e-11    -1.8659405606439e-09
 27 25       1.2418251471802e-08     5.1851676988202e-09
 27 26      -6.5840398317574e-09    -2.3927995748199e-09
 27 27       7.8761900541425e-09     1.1264649857385e-09
 28  1      -5.9842124177429e-09     6.2953327200275e-09
 28  2      -1.4459369173169e-08    -9.6191792281626e-09
 28  3       4.3322586062706e-09     1.2411042938633e-08
 28  4      -1.3717518183439e-09     6.9450034552739e-09
 28  5       1.1608649428348e-08    -2.3742669980087e-09
 28  6      -5.3561471359875e-09     9.7706777860703e-09
 28  7      -2.1512489660185e-09     7.5810117997532e-09
 28  8      -4.8252374830835e-09    -5.0989133990137e-09
 28  9       9.1236307031124e-09    -9.3521357668284e-09
 28 10      -9.8441547887781e-09     8.6640507182132e-09
 28 11      -5.2872079508010e-09     4.4353078332060e-10
 28 12       1.5097800796163e-09     1.1422101728330e-08
 28 13       1.1729294400987e-09     6.3769269088663e-09
 28 14      -7.4854200902730e-09    -1.2555091162687e-08
 28 15      -1.1285349526930e-08    -2.8995281439825e-09
 28 16      -3.9987700376423e-09    -1.2868939364596e-08
 28 17       1.3547699894512e-08    -5.0240430866599e-09
 28 18       5.9976783299304e-09    -4.0231296382191e-09
 28 19       5.9828308111850e-09     2.4076903126747e-08
 28 20      -1.7076206468563e-09     7.0297493121358e-09
 28 21       6.7568822835426e-09     6.6206835770648e-09
 28 22      -1.7182857564118e-09    -6.4790063068409e-09
 28 23       5.8177662386078e-09     3.0391101002094e-09
 28 24       1.0256615907381e-08    -1.3719834401040e-08
 28 25       7.2862411853731e-09    -1.7190061488704e-08
 28 26       1.1932944768267e-08     3.8822245860329e-09
 28 27      -7.8532533415873e-09     9.3663565398238e-10
 28 28       7.7146742118146e-09     7.5903700147099e-09
 29  1       1.4828164683913e-09    -9.4963729164948e-09
 29  2      -5.2024072663868e-09    -4.0393780009935e-09
 29  3       8.9613375906436e-10    -1.0332193634488e-08
 29  4      -2.6546203034510e-08    -1.0518536869597e-10
 29  5      -7.8968296317109e-09     3.7992531761152e-09
 29  6       1.2898928362177e-08     4.2133713046262e-09
 29  7      -4.0922093157687e-09    -5.5516602184105e-09
 29  8      -1.5879555691364e-08     1.0647293736886e-08
 29  9      -1.7448355554848e-09    -4.7281270198920e-10
 29 10       1.4235568403933e-08     4.3172600860381e-09
 29 11      -7.5727525976287e-09     7.9595703474042e-09
 29 12      -3.7357575549999e-09    -2.9021507379642e-09
 29 13      -1.3941719370870e-09    -2.2379680820943e-09
 29 14      -5.4720457379423e-09    -3.4128028259187e-09
 29 15      -9.3748849007481e-09    -7.5344771148343e-09
 29 16      -1.5943131361911e-10    -1.4839342842954e-08
 29 17      -1.4098156330123e-09    -4.0514090223959e-09
 29 18      -4.1659248353476e-09    -4.0254304299435e-09
 29 19      -5.8653517196088e-09     6.0821075101433e-09
 29 20      -7.5116027213210e-09     4.8840856441597e-09
 29 21      -9.9472992639824e-09    -5.4418977218376e-09
 29 22       1.2527498947093e-08    -7.3894300132952e-10
 29 23      -2.3560771931743e-09     2.8175944727828e-09
 29 24       7.1347051673678e-12    -2.1949457944475e-09
 29 25       5.6544803647761e-09     8.2119506996480e-09
 29 26       8.2715364936087e-09    -7.0170916840862e-09
 29 27      -7.6820196220073e-09    -7.5004904060314e-10
 29 28       9.8186305845705e-09    -6.0548284393267e-09
 29 29       1.3415301646068e-08    -5.3030342660995e-09
 30  1       2.5449850040299e-12     2.6163174382161e-09
 30  2      -9.4831317041761e-09    -4.0706413564799e-10
 30  3       9.8552326564631e-10    -1.4488223785183e-08
 30  4      -2.6717354232877e-09    -1.6097058913523e-10
 30  5      -3.4395811822831e-09    -5.6960464968276e-09
 30  6      -1.5682397610820e-09     2.5066165950277e-09
 30  7       5.2349013588367e-09    -3.1802609864484e-10
 30  8       2.9438133981925e-09     2.6245149197882e-09
 30  9      -8.3360194682836e-09    -1.1961680624161e-08
 30 10       3.6986240573920e-09    -5.9401358573052e-09
 30 11      -9.2199356980404e-09     1.0058901488106e-08
 30 12       1.4960815199937e-08    -1.0961973540206e-08
 30 13       1.4413296739744e-08     2.6190845720017e-09
 30 14       5.2002924060607e-09     7.2454351006752e-09
 30 15      -5.5559921566707e-10     4.8239594044517e-10
 30 16      -9.6970479494454e-09     4.6289913828003e-09
 30 17      -6.8431363277234e-09    -4.4856740981764e-09
 30 18      -1.1671860010579e-08    -7.6062494782437e-09
 30 19      -1.3467091270745e-08     2.6037987304179e-09
 30 20      -4.7051121510854e-09     1.2173603448124e-08
 30 21      -1.1011411916063e-08    -6.9038740151160e-09
 30 22      -4.7753426606520e-09    -8.6678508854557e-09
 30 23       4.7234972034286e-09    -9.9055252132187e-09
 30 24      -2.8712373634022e-09    -2.7207462471444e-09
 30 25       3.6526355693228e-09    -1.6264219022622e-08
 30 26       1.4674564559335e-09     1.2143528301492e-08
 30 27      -7.4100854968680e-09     1.2370071039053e-08
 30 28      -4.9370594430906e-09    -7.7672312812389e-09
 30 29       4.3045158480264e-09     1.9166289196218e-09
 30 30       2.9336615844733e-09     7.2467104802195e-09
 31  1       7.0375080305204e-09    -2.1252868327119e-08
 31  2       5.0450003993198e-09     4.0357645428618e-09
 31  3      -5.4997769908346e-09    -1.1590886793377e-08
 31  4       1.3109096059548e-08    -3.6159287812381e-09
 31  5      -7.2488924438808e-09     2.5519726115156e-09
 31  6      -1.5352252832527e-09     4.7817280243854e-09
 31  7       3.4195829812461e-10    -2.2912808920155e-09
 31  8      -3.2337926035620e-09     2.0630923271861e-09
 31  9      -6.3801736202657e-11     6.0110130530346e-09
 31 10       2.5173551698035e-09    -9.5736612187097e-09
 31 11       3.6273946742603e-10     2.1338538750082e-08
 31 12       2.3999151253947e-09     3.5317797193789e-09
 31 13       8.9021995476527e-09     3.0265089207092e-09
 31 14      -4.8253234242705e-09     2.0004900135831e-09
 31 15       2.6283134696646e-09    -2.1806017434121e-09
 31 16      -5.3565656115019e-09     6.2078570204389e-09
 31 17      -2.8999957028681e-09     6.7828031623987e-09
 31 18       4.9652162825009e-10     8.5100840441229e-10
 31 19       2.0333873939664e-09     4.8216433061225e-09
 31 20      -2.9192668542685e-09     7.5323920816559e-09
 31 21      -9.5946079285547e-09     6.3388371841268e-09
 31 22      -9.0945201239253e-09    -1.1418284238910e-08
 31 23       7.5499948546463e-09     4.4245882014361e-09
 31 24      -3.8834559062948e-09    -3.6991573962793e-09
 31 25      -1.6659144421196e-08    -2.3165887848505e-09
 31 26      -1.1668007648664e-08     1.6999895746563e-09
 31 27      -1.2296033660844e-09     1.0685495563756e-08
 31 28       1.0403931562795e-08     2.6586782264928e-09
 31 29      -1.1626717486329e-09    -2.4164336771811e-09
 31 30      -3.6844512504110e-10    -7.1094111751081e-09
 31 31      -8.4574100484866e-09    -9.7414202894913e-10
 32  1      -2.5859596847769e-09     2.9763687982559e-09
 32  2       8.8364365521637e-09    -3.0983852807461e-09
 32  3      -4.1322500563756e-09     1.5415336720043e-09
 32  4       1.4461049381481e-09    -1.0336761273503e-08
 32  5       8.8557267354464e-09    -7.5483898554544e-11
 32  6      -6.2949885477291e-09    -1.0502337936482e-08
 32  7       1.0184110848316e-09     4.0915677341347e-09
 32  8       1.5589336787421e-08     4.9461648407973e-09
 32  9       7.5093552397558e-09     2.2686064190087e-09
 32 10      -2.9246410685110e-10    -4.5934385220568e-09
 32 11      -6.0599198718684e-09     7.1332397405201e-09
 32 12      -1.4834832461810e-08     1.5905547489655e-08
 32 13       3.3141339501102e-09     4.8509526974287e-09
 32 14      -3.5667919510939e-09     1.4891173490391e-09
 32 15       6.0664620318031e-09    -9.8637774610438e-09
 32 16       2.3846379923908e-09     3.8368338741002e-09
 32 17      -5.6834188712766e-09     9.6061561539115e-09
 32 18       1.2519074642016e-08    -1.1789342956031e-09
 32 19       1.4139363897875e-09    -2.4703012374797e-09
 32 20       3.2165665251261e-09     9.8435976281142e-10
 32 21      -2.2487567642246e-09     1.1260862400620e-08
 32 22      -1.1209303646280e-08    -2.3836619246899e-09
 32 23       8.1108596427857e-09    -1.5140901686210e-09
 32 24      -4.2735593451042e-09     3.0248967347148e-10
 32 25      -1.9529343701056e-08    -6.3127494121939e-09
 32 26       5.6275636417729e-09    -3.5181142864065e-09
 32 27      -4.7736958467689e-09    -6.4990089737695e-09
 32 28       1.9509785097610e-09    -5.2988894601069e-09
 32 29       4.4544230241001e-09     3.1586983810302e-09
 32 30      -6.3338835033344e-09     1.0605960653197e-09
 32 31      -6.1097258258161e-09     8.2802843898541e-10
 32 32       2.3941117843103e-09     2.7716425439431e-09
 33  1      -5.6987919214977e-09    -1.5808801506559e-09
 33  2      -6.3049497952633e-09     1.8693686656607e-09
 33  3      -6.5259311172228e-09     5.6418355296446e-09
 33  4      -5.0135463776586e-09     2.5036117574140e-09
 33  5      -2.8602466124758e-09     3.5489005062189e-09
 33  6       1.2003927757380e-10    -5.9835893157072e-09
 33  7      -5.5951698437036e-09    -1.5376659261816e-10
 33  8      -3.2983568380758e-09     1.4331732206945e-08
 33  9       5.3816568675425e-09     7.4193036632553e-09
 33 10      -2.6301553179659e-09     3.4643732167016e-09
 33 11       3.1054917746817e-09    -7.4629575458611e-09
 33 12      -2.6293806927498e-09     1.0053845050429e-08
 33 13       4.4610392894689e-09     4.8688619970871e-09
 33 14       4.7351794036692e-09     5.0841377247610e-09
 33 15      -3.4559567524563e-09    -2.6449997509727e-09
 33 16       6.3735503693295e-09     5.6072885997515e-09
 33 17      -6.0988606241602e-09     1.2420907643643e-08
 33 18      -1.0846508084311e-08    -3.2302870529339e-09
 33 19       8.1841256919084e-09     1.9259026669059e-09
 33 20      -2.6842385120375e-09    -1.0028078122323e-08
 33 21       1.1222989118312e-09     3.9144176124524e-10
 33 22      -7.9002642983712e-09    -1.5354910566612e-08
 33 23       7.9967316705732e-10    -8.4162355436389e-09
 33 24       1.1216687362027e-08    -7.9286217343873e-09
 33 25       4.8516936588540e-09    -1.0574873609178e-08
 33 26       1.1000883207434e-08     4.5369644748112e-09
 33 27      -8.3453805434672e-10     1.6668776564055e-09
 33 28       1.6536663962406e-09    -1.2091366360917e-09
 33 29      -1.5876082489311e-08     5.4897911496190e-09
 33 30      -4.2084551280198e-10    -1.7561834992396e-08
 33 31       4.7015340695444e-09     2.4915476279865e-09
 33 32       5.8793141347490e-09    -3.1509424416937e-09
 33 33      -1.4505262440849e-09     8.7117371697794e-09
 34  1      -3.5689557525599e-09     4.6812668370620e-09
 34  2       1.0910849969535e-08     5.3727361614166e-09
 34  3       1.1130713844996e-08     8.1005522889935e-09
 34  4      -6.1825458176409e-09    -2.4904790289612e-09
 34  5      -1.7194683287627e-09     7.1559503165336e-09
 34  6      -2.8052756551067e-09     6.9460297936089e-09
 34  7       2.2765500951007e-09    -4.4639777885379e-09
 34  8      -1.4407509436488e-08     4.1480366962989e-09
 34  9      -9.4357744467773e-10     2.5492371352148e-09
 34 10      -1.0376299442627e-08     6.5939599933616e-10
 34 11      -2.4011458643133e-09     9.6020933563917e-10
 34 12       1.3379610555375e-08    -4.3229691081878e-09
 34 13      -2.7834464424729e-09     2.9185909003513e-09
 34 14      -1.0875293125906e-09     8.9689900478651e-09
 34 15      -3.0394086894027e-10     7.5496173509464e-09
 34 16       1.5355951649867e-10    -1.7752787463051e-09
 34 17      -5.8034734890858e-09     2.9560152941126e-09
 34 18      -1.3685595663495e-08    -4.9241213638590e-09
 34 19      -2.6638540853061e-09     6.1387266399199e-09
 34 20       4.0817049433715e-09    -8.7264660927431e-09
 34 21      -1.7305173371647e-09    -7.9401293647028e-09
 34 22      -2.8422547387792e-09     3.4985196229861e-09
 34 23      -1.3879900858154e-09    -1.1205115923018e-08
 34 24       7.8776922378632e-09     5.0672197360394e-09
 34 25       7.1180570820603e-09    -1.0252954880124e-08
 34 26       3.4558481918300e-09    -1.3176410971623e-08
 34 27       1.2883690108888e-08    -3.8237299438621e-09
 34 28      -1.2867241478109e-10    -2.0060552634986e-08
 34 29       7.0563724772086e-09    -4.5113353008348e-09
 34 30      -1.9783053122095e-08    -6.3628452833560e-10
 34 31      -3.8207252743832e-09    -1.6095737633889e-10
 34 32       8.1000468018886e-09     3.2716923636332e-09
 34 33       1.2501388631625e-08     3.7644679061411e-09
 34 34      -6.9990368549522e-09     2.3916996433435e-09
 35  1      -1.4881914271661e-08    -1.0698340597469e-08
 35  2      -1.6771994944340e-08    -6.1372319006159e-11
 35  3       3.0644212365513e-09     4.8955500185915e-09
 35  4      -1.2215550645019e-09     2.9385015650431e-09
 35  5      -5.2985506937045e-09    -1.1276442821406e-08
 35  6       1.7427865754584e-09     8.2426174257340e-09
 35  7      -2.0680735718950e-09     1.8420564704472e-09
 35  8      -1.1368207595536e-10     1.0121051269250e-08
 35  9      -1.6457955281174e-09     9.1805444824580e-11
 35 10      -4.7016324343867e-09     1.1057657566184e-08
 35 11       2.5539704885988e-09    -3.2890911719749e-10
 35 12       7.7886626542767e-09    -5.0745534435348e-09
 35 13      -3.7573842332924e-09     1.9625823085302e-09
 35 14      -6.5895772950645e-09    -6.3107722976431e-09
 35 15      -1.6584291586148e-08     8.0721763422461e-09
 35 16      -6.1867796566776e-09    -5.7457874767911e-09
 35 17       1.6633523415006e-09    -9.5397303365139e-09
 35 18      -4.4873643337879e-09    -1.0459163248748e-08
 35 19      -3.1868745559649e-10    -3.6606034613215e-09
 35 20       1.5515074610465e-09     2.2785069091271e-09
 35 21       1.2787893299197e-08     5.8277393909168e-11
 35 22       5.0450067510417e-09     6.4981279029823e-09
 35 23      -9.5390939312644e-09    -1.9467543434399e-09
 35 24       4.6851717820764e-10     5.3373733033907e-09
 35 25       6.1972356321994e-09     1.3818082497471e-09
 35 26      -4.6041514873498e-09     3.7818830370303e-09
 35 27       1.1439705999579e-08    -1.3223240265205e-08
 35 28       7.6989827633293e-09    -1.5563151193940e-08
 35 29       8.3663382437727e-09     3.3709703530009e-09
 35 30      -3.7946159848160e-09     3.3331798191475e-09
 35 31       7.5967868791866e-09     4.1444983510424e-09
 35 32      -3.6899238800215e-09    -6.7909967857878e-09
 35 33       5.4689002064865e-09    -2.9176539275493e-09
 35 34      -1.4692888292640e-09     1.2771614413310e-09
 35 35      -6.5178626800302e-09    -4.3798912779126e-09
 36  1      -1.4991388714294e-09     8.3425647856924e-09
 36  2      -6.1049617479109e-09    -3.4221009913765e-09
 36  3      -2.3265996659644e-09    -1.4738610470651e-08
 36  4       4.5444614772284e-12    -1.5037206185460e-09
 36  5      -6.6865168680088e-09    -9.4282031080321e-10
 36  6       9.8010565009154e-09    -7.2546344112845e-09
 36  7       2.1793756490405e-10     3.4896516976891e-09
 36  8       4.4981421595453e-09    -6.2521470001584e-09
 36  9       2.6663066425380e-09    -2.6155187054733e-09
 36 10       2.7526387060847e-09     8.8270441211181e-09
 36 11      -1.2570821902319e-09     3.7946363903118e-09
 36 12       3.5271409191825e-10    -6.0660400084528e-09
 36 13      -6.5748106435101e-09     5.6069085078863e-09
 36 14      -1.0506233704874e-08    -6.2997923980335e-09
 36 15       1.7166313302304e-09     3.0823598814957e-09
 36 16      -1.0046126827705e-10     1.5732987542359e-09
 36 17       5.9215237287973e-09    -7.3965977613533e-09
 36 18       9.6785433080318e-10     4.0686590410723e-09
 36 19      -5.9695526126569e-09    -4.7496135026872e-09
 36 20      -5.4148197793223e-09     2.6310966372884e-09
 36 21       9.7549876350879e-09    -4.8368913465435e-09
 36 22       3.2018556761368e-09     1.5248568073409e-09
 36 23      -1.4184430541400e-09     1.9381129527985e-09
 36 24       9.9794888399517e-11    -5.1464900786705e-09
 36 25       3.0454191908507e-09     1.4431792451066e-08
 36 26       4.1724691341001e-09     8.3550098630204e-09
 36 27      -7.1215852032871e-09     8.8496250716480e-09
 36 28       1.7963853768828e-09    -4.6711249300831e-09
 36 29       2.3792675282079e-09     2.3242866671522e-10
 36 30      -9.1755308820319e-09     6.5515220785754e-09
 36 31      -8.0076472417207e-09    -4.0045324048084e-09
 36 32       1.1527181479114e-08     3.6318491894948e-09
 36 33       2.0877662284873e-09    -4.3465096246093e-09
 36 34      -9.1533170751716e-09     4.5238368604284e-09
 36 35       3.2501939727610e-10    -1.2291257694643e-08
 36 36       3.1769171938129e-09    -6.6828127252719e-09
 37  1      -5.0429538775229e-09    -6.8710570467543e-10
 37  2      -5.8175406387425e-09    -1.1151703506604e-08
 37  3      -3.5242353874905e-09    -2.8121240751428e-10
 37  4       4.3906484947044e-09     1.5970764590180e-09
 37  5      -8.7705724000760e-09    -1.7578030952267e-10
 37  6      -3.8461067191976e-09     7.2391694427681e-09
 37  7       5.2725043063333e-09     5.1336640497740e-09
 37  8      -3.0965690445085e-09    -2.3921479922246e-09
 37  9       2.7234571012132e-10    -3.8328283292254e-09
 37 10       6.9790870713884e-10     2.1966999237812e-09
 37 11       7.9420208925903e-10     2.6441692723958e-09
 37 12      -2.9560655598353e-09    -4.4481983046003e-09
 37 13       9.6073692058446e-10    -9.3800131711038e-09
 37 14      -1.5461269164497e-09    -3.6838291126044e-09
 37 15       9.4271276744181e-09    -1.7118224232065e-09
 37 16       4.1729413666725e-09     1.4475936558486e-08
 37 17       4.4701737590728e-09    -2.5655305851969e-09
 37 18       8.2002794256846e-10     4.0569453511551e-09
 37 19      -7.6120197562547e-09    -1.8793902758059e-10
 37 20      -9.4008918536878e-09    -2.8426389617994e-09
 37 21       1.2297704808899e-09    -2.3064781433323e-09
 37 22       6.9627744302472e-09     8.3615288692319e-10
 37 23      -5.5400779050060e-10     2.2745225869266e-09
 37 24      -7.6001641457066e-09    -9.1966445181429e-09
 37 25       6.7165817588692e-09    -3.6405378318537e-09
 37 26       5.5815296521022e-09     1.0354992679476e-08
 37 27      -4.9665442923190e-09     4.6013872394898e-09
 37 28       1.3186530488638e-08     3.5579182833010e-09
 37 29       5.1968501599340e-09     6.4482667458622e-09
 37 30      -7.6442404995903e-09     1.3424394358438e-08
 37 31       3.4668512810631e-09    -7.6936495015198e-09
 37 32      -7.0470343279658e-11     5.0764877217990e-09
 37 33       7.3189728648415e-10    -1.5888490954054e-08
 37 34       1.4730078597814e-09     1.6792535771431e-10
 37 35      -9.9158538721247e-09    -8.5528706911652e-09
 37 36      -4.3305283493967e-09    -3.6913145931996e-09
 37 37       5.2662631138689e-09    -3.9742060010390e-09
 38  1       3.8854306870100e-09     1.7182880623013e-10
 38  2       8.2253398429881e-09    -1.1646943162579e-10
 38  3      -2.9189704338006e-09    -2.2133121711145e-09
 38  4       7.6160519661233e-09    -3.4118700499489e-09
 38  5      -7.0317756822343e-09     9.2733036375738e-09
 38  6      -1.1873965356965e-08     3.2001633884569e-09
 38  7       9.8878720110341e-11    -2.1030932401409e-09
 38  8       2.8861932274991e-09     3.7799506046670e-09
 38  9       2.4014497719189e-09     6.0053119723419e-10
 38 10      -3.2942813656096e-09    -6.5212338702631e-09
 38 11       9.4313225503464e-11     9.0513339711186e-09
 38 12      -3.6013164789526e-09    -4.7750964742425e-09
 38 13       7.7213627866885e-10    -1.0339511983488e-08
 38 14      -3.9291970412567e-09     2.5406596441964e-09
 38 15       2.4018741179346e-09    -4.8816824652499e-09
 38 16      -5.5161128594832e-09     8.1309698542316e-09
 38 17       2.6547532018380e-09     1.5921280824067e-09
 38 18       9.4780599276763e-09    -2.1538386407072e-09
 38 19       1.9518704045838e-09    -1.7753767731353e-09
 38 20       1.5329345805491e-09    -2.1674163704250e-09
 38 21      -1.1936139570292e-10     1.2068229815320e-09
 38 22       8.0633475768586e-10     8.0466301084145e-09
 38 23      -1.2084695927941e-09     6.4517965754825e-09
 38 24      -1.2055152464209e-08     5.5229015069242e-11
 38 25      -1.7509469165436e-09    -3.5878444482502e-09
 38 26      -1.1035641772764e-09     4.8678876154185e-09
 38 27      -1.4070219169155e-09     8.9221713290756e-09
 38 28      -4.6652186846590e-09    -5.2750131243885e-09
 38 29       6.8098477112636e-09     2.8052864479671e-09
 38 30       4.0125582420007e-10     2.5277927981346e-09
 38 31       3.5679176864034e-09    -5.8849096622756e-09
 38 32       6.3966329298592e-09     2.6804173961495e-09
 38 33       2.6073795367804e-09     1.3902514774380e-08
 38 34      -7.7497412760639e-09     2.7901265003270e-09
 38 35       5.0068696156410e-09     2.8727400745269e-09
 38 36       7.8669221135377e-10    -9.1804018297539e-10
 38 37      -2.9161824709225e-09     2.4508592748820e-09
 38 38       2.1752315724153e-09    -6.8369288873189e-10
 39  1      -5.1271296893497e-09     3.6806504479464e-09
 39  2       3.4750456667068e-09     7.7051786097080e-09
 39  3      -5.1197310330490e-09     7.2307065847082e-09
 39  4      -5.2866114105561e-09    -5.2528904998422e-09
 39  5       3.9193187828950e-09     2.0450753815914e-09
 39  6      -2.7797051662380e-09     3.1798950820780e-09
 39  7       3.8721079543537e-09    -5.7489060680731e-09
 39  8       1.3600808396285e-09     9.8569468749559e-09
 39  9       7.6949162869096e-09     6.3828436973685e-09
 39 10       1.5430337774797e-10    -2.0855832662697e-10
 39 11       1.4213463492531e-08    -2.6422237710983e-10
 39 12      -3.9603460497214e-09     9.4027540110861e-09
 39 13      -1.6530193263072e-09    -5.4046760052460e-09
 39 14      -3.8677594140700e-09     3.1820608687222e-09
 39 15      -4.9615561918811e-09     1.2090784398974e-09
 39 16      -1.0560404730306e-09    -2.9718674978987e-09
 39 17      -1.2190957725469e-09    -1.7581831728676e-09
 39 18       1.5598165318555e-09    -2.3023713123524e-09
 39 19       5.4355941597676e-09     5.4728427987223e-09
 39 20       6.6069954601767e-10    -1.0951190021399e-08
 39 21      -4.0811378023048e-09    -8.2001205865979e-10
 39 22      -5.0213632699684e-09    -5.3174847700317e-10
 39 23      -2.9148696305357e-09     7.1652929472890e-09
 39 24      -9.3738116645708e-09     8.3436432754417e-09
 39 25      -4.5396018725216e-09    -5.2159333378298e-09
 39 26      -1.8590273636966e-09     7.4694161471271e-09
 39 27      -8.1912485527529e-09    -2.5252716402189e-09
 39 28      -3.1500303792877e-09    -1.1464380415250e-08
 39 29       3.2392852428654e-10    -2.9480261496857e-09
 39 30       4.9752518477341e-09    -1.0500691031781e-08
 39 31       1.5646677995743e-09    -1.0570852807464e-08
 39 32       1.1296754597455e-09     5.7396504607188e-09
 39 33      -7.2665851944937e-09     3.6252697656392e-09
 39 34      -2.1517657905059e-09     1.8930742545004e-09
 39 35      -1.2116549759542e-08     2.0974358724846e-09
 39 36       4.3695411068726e-09    -3.1080543999739e-09
 39 37       1.2913240854848e-10    -4.6362680978354e-09
 39 38       4.7181742207407e-10     7.4183252660202e-09
 39 39      -1.1772687700207e-09     1.4047299731148e-09
 40  1       1.7423648235648e-09    -2.0117531708971e-09
 40  2       1.0935646743312e-09     1.2893745957570e-09
 40  3      -2.8944008974563e-09    -2.7631302659831e-09
 40  4       1.9229835197075e-09    -6.1705373154269e-09
 40  5       1.1827334981037e-08     2.3909953088538e-09
 40  6      -2.4283081757083e-09     1.6315548389846e-09
 40  7      -3.0350920777309e-09     3.9908647865336e-09
 40  8       6.3283730919996e-09     7.5138573242479e-10
 40  9      -1.8846997537982e-09     2.3540495115886e-09
 40 10      -5.5481033094288e-09     3.9969684123174e-09
 40 11       4.2259364429739e-09    -2.1205843243261e-09
 40 12       6.2348600353274e-09     2.8354711163434e-10
 40 13      -1.7984620903192e-09    -4.5934893294662e-09
 40 14       1.7618848801995e-09     6.7362915810719e-10
 40 15      -3.9754798079778e-09     1.1154043779078e-09
 40 16      -2.0597821494261e-09    -2.3237956408960e-09
 40 17       1.9229779082207e-10     1.8191031427977e-09
 40 18       9.4561420701443e-11     5.9403752691915e-10
 40 19      -1.8524366399600e-09     1.3592839491302e-09
 40 20      -7.2709104567142e-09     5.7070891579125e-09
 40 21      -3.4415518024424e-09    -2.0560627423977e-09
 40 22      -1.1123102021095e-08    -1.5239447840606e-08
 40 23      -2.6633067803719e-10    -1.1960041297278e-08
 40 24       3.8954777572264e-09     5.6499401062739e-09
 40 25       1.9732890235331e-10    -3.3673972200552e-09
 40 26       7.9555768316874e-09    -3.8947822748870e-09
 40 27      -1.0712897209908e-09     2.4965398006742e-09
 40 28       1.8201373910133e-09     5.7497393387504e-09
 40 29       2.7953014219675e-09     1.5895422220095e-09
 40 30       1.0134639933505e-09     1.8258945672474e-09
 40 31      -5.8587515330836e-09    -9.5625620901769e-11
 40 32      -3.4220533694975e-09    -4.4886198448756e-09
 40 33      -3.4112968439355e-09    -2.3192471548650e-09
 40 34      -3.1401177789132e-10     1.3960759463765e-09
 40 35       7.4008228539111e-09    -8.0232231652599e-09
 40 36       4.0367077573109e-09     4.8576184408998e-09
 40 37      -4.0123783330535e-09     7.8644014741651e-10
 40 38      -5.1769749655786e-10     3.8082832443964e-09
 40 39       6.7393344692626e-09     3.2872322766840e-09
 40 40      -1.0274900486482e-09    -2.1911794582733e-10
 41  1      -4.5563812830672e-09    -3.4437193626428e-09
 41  2       3.8786472903344e-09     2.0554645866564e-09
 41  3       4.9715985210972e-09     4.5727200958701e-09
 41  4      -2.6408026851471e-09     2.9491152997992e-09
 41  5       4.1685953319306e-09    -2.7865161418086e-09
 41  6       5.7427795101902e-10     2.9509418833227e-09
 41  7      -2.4118637600884e-10     1.4201051907403e-09
 41  8      -2.9107233766269e-09    -2.4042016896475e-09
 41  9      -4.7563960354524e-09     3.4682336135068e-09
 41 10       4.1804829189506e-09     2.2361306429052e-09
 41 11       2.3558088458556e-09    -6.6719950221910e-09
 41 12       2.7406491281832e-09     9.3668108528120e-10
 41 13      -2.0470469090876e-09     1.4190149633908e-09
 41 14       4.0817660795589e-09    -2.4987518908386e-09
 41 15      -1.8756753406738e-09     1.4832018168433e-09
 41 16      -1.1933914620835e-09    -3.1077580632611e-09
 41 17      -1.9793067515332e-09     2.2878044488249e-09
 41 18      -9.4787715725279e-10     6.5956160966817e-09
 41 19       6.0963206069555e-10     1.3710460467163e-10
 41 20      -2.0488924956209e-09     6.5110424700046e-10
 41 21       8.7738783549860e-11    -2.0203027975681e-09
 41 22      -9.2267860995589e-09    -2.4957073492251e-09
 41 23       2.1809675117659e-10    -1.3512178096607e-08
 41 24       5.6187158020385e-09    -7.0294831096688e-10
 41 25      -1.7313126122588e-09     3.9878708799389e-09
 41 26       6.0421401217129e-09    -8.1612331881477e-09
 41 27       2.0798498214120e-09     3.9017383491174e-10
 41 28      -9.5600659811114e-10    -5.3082593681642e-09
 41 29      -4.4151835678066e-09     5.7965992338599e-09
 41 30       2.6085117747461e-09    -1.6168859406982e-10
 41 31       1.0682592133441e-08     1.8321262868609e-09
 41 32      -2.8558657020470e-09     5.3316973124955e-09
 41 33      -4.3451544127873e-09     1.0028290188143e-08
 41 34      -3.8009334721015e-09     2.9434184483366e-09
 41 35      -1.3575940477816e-08     2.9448220625118e-09
 41 36       2.4965957660216e-09    -1.9556923725348e-09
 41 37       7.8503955945321e-10    -1.0267618750922e-08
 41 38      -9.1769237333917e-09    -1.4620605115940e-10
 41 39      -5.6356085938339e-09    -2.2155469365163e-09
 41 40       3.1513048252875e-09    -5.0275843905763e-09
 41 41       3.5797281052645e-09     6.7919104036683e-09
 42  1      -1.7774282868536e-09     2.7479051652360e-09
 42  2      -2.2318137133609e-09    -4.9547605761275e-09
 42  3      -1.2413289126406e-09     7.4990504636826e-09
 42  4       3.9084674563524e-09     2.4384370148763e-09
 42  5      -7.4567438445597e-09    -5.6682743153593e-09
 42  6       8.7941461046247e-10    -3.8097961758122e-10
 42  7       3.5778004225800e-09    -3.8074554538366e-09
 42  8       5.5507119414704e-10     1.9176192513673e-09
 42  9      -4.4430727508417e-10     3.3903948145830e-09
 42 10       5.3561958128921e-09     6.7061459566593e-09
 42 11       3.8362041815749e-10     3.6507027103849e-09
 42 12       5.1945804328235e-09    -8.6530376943022e-09
 42 13      -1.9675888211484e-10     3.7473686833846e-09
 42 14      -5.4360978988641e-09     4.2048691018909e-09
 42 15      -1.5268930514789e-09     6.8335800351421e-09
 42 16       7.7517654619990e-10    -4.3340586305437e-09
 42 17      -3.6575968809421e-09    -4.1577842145462e-09
 42 18      -1.1188337052418e-08     2.3405595541294e-09
 42 19      -2.2115756036887e-09    -3.5856727524388e-09
 42 20       7.2093198618305e-09     1.1602397875503e-09
 42 21       2.9293393490697e-09    -2.7210411014210e-09
 42 22       1.4797300829845e-09    -1.7831731816350e-09
 42 23      -4.8350850859890e-09    -3.0402205526186e-09
 42 24       3.8122407300780e-09     1.8273253544157e-09
 42 25      -7.0758980159532e-09     3.3039738872519e-09
 42 26      -2.9175928021219e-09    -6.3098516727862e-09
 42 27       6.5268253754276e-09    -2.7330904355720e-09
 42 28      -3.6774185555944e-09     2.1131018255992e-09
 42 29      -4.6416129030266e-09    -1.0036570236820e-09
 42 30       4.6090254973883e-09     2.1752104729944e-09
 42 31       5.7145154179433e-09     5.0958740129714e-09
 42 32       6.0975103404546e-09     6.0472748297591e-09
 42 33       4.8233445266897e-09     6.4651830956245e-09
 42 34       2.4650684131145e-09     9.7018195245913e-09
 42 35      -5.4472318581500e-09    -1.3299395365691e-09
 42 36       4.5430855582539e-09    -5.8583284214849e-09
 42 37      -5.5522092967383e-09     3.3196831274770e-09
 42 38       2.6904576334292e-09    -1.0897937287377e-08
 42 39       3.8580733112938e-09     1.0513241882437e-08
 42 40       2.1865784164333e-09    -2.8535920124790e-09
 42 41      -7.4005118606645e-10     1.9384072206769e-09
 42 42      -7.7861745958124e-09     1.9063925977133e-09
 43  1      -9.3513809745905e-10     4.0252573298230e-09
 43  2      -8.7073354867052e-09    -2.9367805054487e-11
 43  3       2.2822255160542e-09    -4.2274705661767e-10
 43  4      -3.7031220886188e-10     1.1885943924086e-09
 43  5      -8.6174270078066e-09     2.9842884107247e-09
 43  6       5.8927319590298e-09     1.8580787126621e-09
 43  7      -7.1022076559531e-10    -1.4043581521769e-09
 43  8      -5.9942281649414e-10     2.4089619328819e-09
 43  9      -3.1944938958936e-09    -6.8454259183989e-09
 43 10       1.0022035217640e-09     1.2613173984553e-09
 43 11      -3.3284335302211e-09     6.6457613746817e-09
 43 12       2.3954274983916e-10     8.4603451432246e-10
 43 13       1.6629144446205e-09    -2.5678845869423e-09
 43 14      -3.7579834445492e-09     1.0041374873636e-09
 43 15       1.7367936867069e-09     7.6723045074080e-09
 43 16       1.8099242473098e-09     1.3996523026328e-09
 43 17       6.4251860275003e-10    -2.6502801960494e-09
 43 18      -1.9817773922432e-09    -4.3469461066171e-09
 43 19      -8.7380276220892e-09    -4.8734678652215e-09
 43 20      -8.2349685671849e-10     8.1029212277077e-10
 43 21       1.1314314249986e-09     4.9580151207153e-09
 43 22       6.2395904488351e-09    -6.3411534968841e-10
 43 23      -9.3340096470899e-10    -8.3165920270485e-09
 43 24       5.7779851142994e-09    -1.6910110298778e-11
 43 25      -4.5324822685073e-10     1.7467874658479e-09
 43 26      -3.9358899087712e-09     2.4724739348394e-09
 43 27       4.7539605654710e-09    -1.9215634220931e-11
 43 28      -2.4088504292676e-09     8.5682545606905e-09
 43 29      -6.4714382377713e-11     1.6917367657987e-09
 43 30      -1.0149019783052e-08    -6.0275451775244e-09
 43 31      -3.7125977994118e-09    -7.8646497084205e-11
 43 32      -3.9604987357839e-09     6.0747401592584e-09
 43 33       4.4640653755006e-09    -7.4358252346266e-10
 43 34       2.1074000605435e-09    -7.9585389761324e-10
 43 35      -7.7082306189702e-10     4.7806178528513e-09
 43 36       4.9397886679816e-10    -3.7247351962637e-09
 43 37       2.8100951343515e-09     5.2021595046631e-09
 43 38      -4.1289382479341e-09     4.3618967100877e-10
 43 39       6.2116713750799e-09    -6.6005049280729e-10
 43 40       1.0884559948947e-08     1.2974804030909e-09
 43 41      -2.2703608587346e-09     3.1609544837263e-09
 43 42      -9.1121285928029e-09     5.5770931140273e-09
 43 43      -2.3142957243468e-09    -9.5695186082706e-09
 44  1       5.0295451601822e-09    -1.6772661883992e-09
 44  2       7.1655160023374e-10     3.5818430146071e-09
 44  3       1.4408279109822e-09    -6.2644462362132e-09
 44  4       9.7592159277319e-10    -7.6391215458225e-10
 44  5       2.8504920639651e-09     4.1805183846082e-09
 44  6      -7.6244086465748e-09     2.0104798560956e-09
 44  7       2.7075852824736e-09     9.5730149271196e-09
 44  8      -2.8300375769187e-09     6.7182128714753e-10
 44  9      -1.7808682514750e-09    -4.4156709317611e-09
 44 10      -3.9766302582827e-09    -4.1350040196138e-09
 44 11      -1.7701923878015e-09    -3.4754263721520e-10
 44 12      -2.2766816199087e-09    -2.3375557145910e-09
 44 13       2.8690790563380e-09    -4.5171334929886e-09
 44 14      -1.2075510111408e-09    -5.3537572437548e-09
 44 15       2.0097053369292e-09    -6.7355870026865e-09
 44 16       4.9379984807634e-09     4.5611650455219e-09
 44 17       3.6492880214098e-09     3.0407443910192e-09
 44 18       5.6526988223074e-09    -2.6996407450236e-09
 44 19      -1.7401234337670e-09    -3.1059902394412e-09
 44 20      -4.2829101033099e-09    -1.2323972087397e-09
 44 21      -9.4967652514259e-09    -3.2638241963922e-10
 44 22       5.7132984637080e-09     2.0694390151300e-09
 44 23      -1.4505339477446e-10     6.2560296720373e-09
 44 24       1.1344735741016e-09    -7.0586122126203e-09
 44 25       3.3942102609551e-09    -1.1099770240474e-10
 44 26      -3.7584106377669e-09    -6.8216951324589e-11
 44 27       3.5792276493168e-09    -2.7497195494155e-09
 44 28      -1.4851707621889e-09     4.0830627641562e-09
 44 29      -6.6415066697266e-09     4.4519023212134e-09
 44 30       4.7399817959391e-09     3.9198787655632e-09
 44 31      -2.2033004669864e-09     4.6423001685058e-09
 44 32      -4.5692600865728e-09     7.4837908427314e-10
 44 33      -4.4605951324250e-09    -2.9039019029493e-11
 44 34      -3.8058532647870e-09     4.5537998501802e-09
 44 35      -6.8370000332868e-09    -3.5895699192435e-09
 44 36       3.3986781142994e-09    -7.7808517650736e-09
 44 37       9.6729841765534e-09     6.7439863467193e-09
 44 38       3.2919234377445e-09    -6.4174770799291e-09
 44 39       6.9149209491364e-09     3.1410925392394e-09
 44 40      -2.8083535199948e-09     7.6368025869812e-09
 44 41       1.7612779886751e-09    -2.7140842038152e-10
 44 42      -1.5000421549774e-09    -1.4136880945076e-09
 44 43       2.5104998897772e-09    -3.5891027618230e-09
 44 44       3.3908504450514e-09    -2.0772815810630e-09
 45  1       4.0486164473405e-09    -4.5831110827200e-09
 45  2       1.3843066735807e-09    -1.8887951460420e-09
 45  3      -8.5131377330177e-10    -4.7229913354286e-09
 45  4       2.4146288037628e-09    -1.6389043160001e-09
 45  5       3.5141568223467e-09    -6.6124741885191e-10
 45  6      -4.3744070807326e-09     9.5742005529144e-10
 45  7      -6.2491123582145e-10    -2.0700624845480e-10
 45  8      -3.2273907548467e-09     2.4577995488073e-09
 45  9       2.4666765269470e-09    -4.2551541269567e-09
 45 10      -4.0409389721183e-10     2.1754621240127e-10
 45 11       2.4358549150839e-10    -2.7440541769779e-09
 45 12      -3.7798149778747e-09    -1.4323939214660e-09
 45 13      -4.2346020992163e-09    -2.1174831676616e-09
 45 14       2.1805822918710e-09    -5.7303989854977e-09
 45 15      -3.6517899446912e-09     4.1923907176932e-10
 45 16       5.4031912491304e-09    -5.4817848998448e-10
 45 17       1.5597092328354e-09    -1.2654854576361e-09
 45 18       2.4463149704889e-09    -5.5142105017172e-09
 45 19      -3.4893788265325e-09    -3.1025061537079e-09
 45 20       4.6913938394026e-09     7.3298489731769e-10
 45 21      -3.6397432399279e-09    -7.0302225834860e-10
 45 22       4.5069879582301e-09     3.6812667590536e-09
 45 23       1.0421531438228e-09     5.3748898438637e-09
 45 24      -8.8849582311800e-09     3.8047529801496e-09
 45 25       7.4159414808939e-09    -3.2904827299597e-09
 45 26      -1.3483411888887e-09     4.4127142149174e-09
 45 27      -6.2744691261939e-09    -3.0235528072279e-10
 45 28       6.8406221016866e-09    -1.5836685182765e-09
 45 29      -7.7675506711723e-09    -3.7472396115914e-09
 45 30      -1.9015862498404e-10     2.3131887823999e-10
 45 31      -3.1358328525195e-09    -3.3059988430536e-09
 45 32      -2.9129633043592e-09    -2.2449120998480e-09
 45 33      -2.8714645095634e-09    -2.9120422044864e-09
 45 34      -1.3772298527708e-09     4.8172931598824e-09
 45 35      -5.8748862682311e-09     6.4880120817078e-09
 45 36      -7.1993088441930e-09     8.6040120626377e-09
 45 37      -6.6393506859034e-09     3.9073901667229e-09
 45 38      -4.1117489756134e-09     3.5268995117804e-09
 45 39      -1.3265635083297e-09    -7.7980476609153e-09
 45 40       2.2867976540535e-09    -3.0889721529621e-09
 45 41       1.0170762201651e-09     4.8467829625616e-10
 45 42      -2.6031353363730e-09    -1.0760869341841e-08
 45 43       3.1075114030819e-09     9.6867627701556e-10
 45 44       1.2639138888034e-08     2.1412999511179e-09
 45 45      -1.4227148159995e-09     6.5760469841221e-10
 46  1      -2.8057557751210e-10    -7.6092641159452e-11
 46  2       6.8903811896980e-09     1.1024077440426e-09
 46  3      -3.3599491244997e-09     7.7310083791324e-10
 46  4       2.3145706888236e-09    -6.5191660709016e-09
 46  5      -3.6271920519296e-09    -7.2695070289212e-09
 46  6      -6.0260011487982e-09    -1.8623092118335e-09
 46  7       4.5813543047468e-09    -8.9345360182241e-09
 46  8      -2.0340896742090e-10     2.4453079139908e-09
 46  9       8.4979503318113e-09     6.5692731610931e-09
 46 10       2.8417111172974e-10     9.8026705361247e-10
 46 11      -2.2802270368129e-09    -1.9035851248664e-09
 46 12      -3.9049588444532e-10    -4.7224286295369e-10
 46 13      -3.7683994263907e-09    -1.1763440915077e-09
 46 14       1.4847546390786e-09     8.2831232674612e-10
 46 15      -3.7996582645603e-09    -1.2220952705919e-09
 46 16       1.7587100168168e-09     3.3868819321971e-09
 46 17      -5.3461925580544e-09    -3.4796132984389e-10
 46 18       3.3405564295822e-09    -4.6861855229882e-09
 46 19      -7.8752492986473e-10    -3.9094963857007e-09
 46 20      -1.1774500169242e-09    -5.2450602967600e-09
 46 21      -5.2562220710254e-09     2.0922688546332e-09
 46 22       8.1362365055313e-09     1.4148854718519e-09
 46 23       2.2167770931222e-09     3.9080143739264e-09
 46 24      -2.7144028820149e-09     4.8246032114906e-10
 46 25       4.1229507398868e-09    -7.4372206143267e-09
 46 26       4.4509917611146e-09     1.1311691070530e-08
 46 27      -2.7444567956292e-09    -4.7155794860126e-10
 46 28      -1.0200741260231e-09    -6.1123874432169e-09
 46 29      -1.7531109320444e-09    -4.0581610898331e-09
 46 30      -4.1792239166791e-09    -7.8692566455426e-09
 46 31      -2.4497817665393e-09     7.6168831266817e-11
 46 32      -2.6205023813805e-09    -2.4200596137490e-09
 46 33       1.4346505955304e-08     1.1272118634775e-10
 46 34      -2.0360097646292e-09     3.4050551964744e-09
 46 35      -5.2875703399733e-09     7.7494074061453e-10
 46 36       8.0847505585027e-10    -1.1679438084207e-09
 46 37      -4.4171787798555e-09     7.0904392143047e-09
 46 38      -6.5878447164589e-09    -3.0881081334062e-09
 46 39       7.7651169061392e-09    -8.1415934194563e-10
 46 40       9.1912736856479e-10    -4.8912647842249e-10
 46 41      -1.5741840680368e-09    -3.9398599148319e-09
 46 42      -7.7011582947100e-11     6.9704347651023e-09
 46 43      -2.7348075551908e-09     1.1266721901365e-08
 46 44       2.4656444475837e-09    -3.2751857957924e-09
 46 45      -1.8307873040659e-09     4.3429157447394e-09
 46 46      -3.6872340401495e-11    -2.3228306276147e-09
 47  1      -6.9060203877625e-09    -2.1747171165442e-09
 47  2       4.2638388526292e-09    -4.8421657130216e-10
 47  3       1.8461157167118e-09     4.2443941995527e-09
 47  4      -4.3082112211128e-10    -1.2224849795174e-09
 47  5      -2.1673659515169e-10    -2.9034242784550e-09
 47  6       1.9210843512815e-09    -2.2092247144959e-09
 47  7       3.0352786778950e-10    -6.0617576159535e-09
 47  8       4.1013834142901e-09    -1.2678668502425e-09
 47  9      -1.1478913293290e-09     2.6674459298681e-09
 47 10       4.2759384077803e-09     3.5324421792209e-09
 47 11       1.2578326446917e-09    -2.4641465630309e-09
 47 12       1.0097103912528e-08     2.3498466080068e-09
 47 13      -3.5691443503187e-09    -2.0602737320965e-09
 47 14       1.4458304651061e-09    -8.5744555505639e-10
 47 15      -1.8832035404109e-09     7.5588592022016e-10
 47 16      -3.9508894880171e-10     4.6505825800538e-10
 47 17      -2.4700495216481e-09     4.2913139292091e-09
 47 18      -1.2395284779219e-09     9.3288612867709e-09
 47 19       2.5546994158708e-09     2.5777966227474e-09
 47 20      -8.7792309220205e-09     1.9345695096668e-09
 47 21      -6.0848056660392e-09    -1.0203882585942e-09
 47 22      -6.5253984802872e-09    -3.0093483993066e-10
 47 23       3.5365854344806e-09     4.6500672298479e-11
 47 24      -2.2056018212033e-09    -1.1500915675194e-09
 47 25      -9.8402855570861e-10    -9.9366436453708e-09
 47 26       8.5061565600670e-09     9.6742149420195e-10
 47 27      -4.8175631950584e-09    -1.7327442681588e-09
 47 28       1.3978251770187e-09    -5.7664947121722e-09
 47 29       6.5066219986330e-09    -8.4160459808048e-11
 47 30      -2.2709230716976e-09     1.8068730246900e-09
 47 31       1.2845876790800e-09     2.3056342082208e-09
 47 32      -3.1214572391873e-09    -2.9589954852670e-10
 47 33      -5.6994101779884e-09     3.2177779864778e-09
 47 34       1.5360736632467e-10     1.9691202716988e-09
 47 35      -7.3397678588207e-09     9.8357517071439e-10
 47 36       7.7976093326346e-09    -3.8860888283058e-09
 47 37       7.4578645267622e-09     3.0745624290902e-09
 47 38      -6.5017908201069e-10     8.2616166553950e-12
 47 39      -7.2549956772722e-10     8.0705500771765e-09
 47 40      -7.8536424036942e-09     7.5748065994518e-09
 47 41      -3.6233968258093e-09     5.5825135201852e-09
 47 42      -2.0370433197388e-09    -3.9848696768879e-09
 47 43       6.2380325239508e-11     3.2487948963362e-09
 47 44      -2.6053104921359e-09     8.4933811087752e-09
 47 45       6.7730728139022e-09     3.3197934495326e-09
 47 46      -1.5499294412307e-09    -3.1407073943918e-09
 47 47       4.2753750289144e-09    -4.8322232299764e-09
 48  1      -6.7566234659522e-11     6.4438238316649e-10
 48  2       5.0250234962532e-09     1.1163396109469e-09
 48  3      -3.6286592545695e-11     3.2528075205652e-09
 48  4      -1.8836663381614e-09    -1.5760686093290e-10
 48  5       6.1051462816303e-09    -6.6205986502762e-10
 48  6       4.6137593082445e-09     4.0571677660547e-09
 48  7      -1.3268017636700e-09     3.1752849707352e-09
 48  8       1.1876080577868e-09     2.2487766106163e-09
 48  9       3.7910451643112e-10     4.5931761087195e-09
 48 10      -3.0141099243678e-09     2.8719560104174e-09
 48 11       1.6148441291789e-09     5.7430668351503e-10
 48 12       1.1241309169793e-09    -2.9263718379316e-09
 48 13       3.5410119853901e-09     7.3273809728986e-10
 48 14       6.2580132114888e-10     5.3101934294322e-10
 48 15       4.5664902779171e-09     1.0206454950693e-09
 48 16      -8.3889770584237e-10     1.7600797250723e-09
 48 17       9.7606327618618e-10     1.9464679775753e-09
 48 18      -1.7089519724880e-09     3.3220520736030e-09
 48 19      -1.8188598945704e-09     3.0657768641274e-09
 48 20      -2.4721778946841e-09     5.0529790976849e-09
 48 21       1.6389708096809e-09    -1.1215335496569e-09
 48 22      -5.7901752049510e-09     3.3449041500985e-09
 48 23      -2.6471078421702e-09    -1.5090425217502e-09
 48 24      -5.6401951868740e-09    -5.9072122789490e-10
 48 25      -2.5229216061971e-09    -1.6045839811071e-10
 48 26       3.3018500810953e-10    -5.6982348157239e-09
 48 27      -7.6628013514740e-09     6.2636012419593e-09
 48 28       1.4507583326132e-09    -7.7368590969410e-09
 48 29       3.0114741764660e-09    -5.0025051464752e-09
 48 30      -5.6271993078700e-10    -6.2737382187180e-10
 48 31       2.6298445269422e-10    -2.6592173943965e-09
 48 32       1.4026578884340e-09    -1.4013039532278e-09
 48 33       1.5763431994911e-10     4.4139363091657e-10
 48 34      -1.0082887929160e-09     6.1238865606499e-09
 48 35      -5.5658369837815e-09    -9.5388573236333e-10
 48 36      -2.6893940780614e-09     5.5635715115721e-10
 48 37      -1.8619273863402e-09    -2.5305972910944e-09
 48 38      -1.0068264164248e-08    -1.0577622616212e-09
 48 39       4.7164387371369e-09    -9.4892408557063e-09
 48 40       2.3968738616012e-09     5.0614468437211e-09
 48 41      -2.3073092924927e-09    -8.4218914794710e-09
 48 42       1.8202558457005e-09     2.3958417399095e-09
 48 43       4.9464301312414e-09     5.0749138787515e-09
 48 44       9.4239767688093e-11    -2.2071630981576e-10
 48 45       5.7975452215889e-09     3.3439503994812e-09
 48 46      -2.4021822543721e-09     9.1574109145681e-09
 48 47       3.0762618275188e-09     5.3366673918294e-09
 48 48       6.2033298049941e-09    -1.6982436967207e-09
 49  1       5.7855908991562e-09     2.6605365239492e-10
 49  2       6.5097092564739e-10     3.6130943375430e-09
 49  3       1.4706704488317e-09     9.6081894912985e-10
 49  4       8.2155754726711e-10     9.5398337906571e-09
 49  5       1.7985066697426e-09     1.1999339215805e-10
 49  6      -1.0826696452301e-09     3.1071929466997e-09
 49  7       3.3147296716987e-09     2.7653737528849e-09
 49  8      -2.7787878897247e-09     3.1273261949181e-09
 49  9      -1.6106865347481e-09     4.4589327147759e-09
 49 10      -5.2329154244096e-09    -1.6673092420368e-10
 49 11       4.5485615555694e-09     1.2262004496250e-09
 49 12      -3.3921692155388e-09    -2.1517703765060e-09
 49 13       3.3688575753217e-09     2.7209920669728e-09
 49 14      -1.2478515074270e-09    -2.0801560005891e-09
 49 15      -8.6432762487226e-10     3.3974611279704e-10
 49 16      -1.2932072798398e-09    -4.3220953616886e-09
 49 17      -2.9897933477766e-09    -1.4202230814114e-09
 49 18      -5.6509917727374e-10    -1.1715228006641e-09
 49 19      -2.2609492044661e-09    -8.0336881328917e-10
 49 20       5.2920334119707e-09     3.7691836799240e-10
 49 21      -4.9414147973945e-10    -3.8066393973673e-09
 49 22      -3.4721813154585e-10     4.5748489688131e-09
 49 23       2.3723227023823e-09    -3.9476998148381e-10
 49 24       3.0810786414068e-09     1.7439359374236e-09
 49 25      -4.2602367580952e-09     3.9149242019874e-09
 49 26      -7.1352524428760e-09    -4.0963269744573e-10
 49 27      -3.4478770004305e-09     3.9358785557446e-09
 49 28      -3.8481958277721e-09    -1.1348107015235e-08
 49 29       9.7214865657884e-10     5.8227858848666e-10
 49 30       3.6354377767371e-09     2.8632750360032e-09
 49 31       2.6093794038398e-10    -6.3747261228127e-09
 49 32       2.7309561113108e-09    -5.0873503190486e-09
 49 33       1.1847405278461e-09    -1.8444005054233e-09
 49 34       3.9152407369516e-09     2.3686716962706e-10
 49 35       1.8889239401818e-09     4.1116259887612e-09
 49 36      -4.1041922107662e-09     1.8787904991020e-09
 49 37      -6.2004197749347e-10     1.7449397025849e-09
 49 38       9.1046470782355e-10    -1.2526640770698e-09
 49 39       2.6976562482517e-09     1.2821421848303e-09
 49 40      -2.2632662369560e-09     1.6820022655280e-09
 49 41      -9.1158362419289e-10    -1.8353062190522e-09
 49 42      -3.5420982662147e-09     1.0388068049567e-09
 49 43       4.4143570398557e-09    -6.5216581619014e-09
 49 44       5.4144026144760e-09     6.0327867688685e-09
 49 45       1.3072915065275e-09    -1.5140069364488e-09
 49 46       2.4732995810004e-09     8.2604689124141e-10
 49 47       2.9201003484542e-09    -4.7978963581068e-11
 49 48      -1.2956723377275e-09     9.2198335932818e-10
 49 49       1.9532531541538e-09     8.7402263191233e-10
 50  1       3.2248731799025e-09    -1.5339699978177e-09
 50  2      -7.4288192957321e-09    -2.5015187717344e-09
 50  3       9.4368716163108e-10    -9.5116940683461e-10
 50  4      -7.6032093678200e-09     1.0777466985698e-10
 50  5      -2.0793706468367e-09    -1.4768500992614e-09
 50  6       1.2522600589330e-10     8.1254368106838e-10
 50  7       4.1183701392062e-09     3.7681283056130e-09
 50  8      -4.3392967032510e-09    -5.9096367463372e-10
 50  9       1.0745472054633e-10     3.7921390393485e-09
 50 10      -5.0526210138679e-09    -4.8836730778732e-10
 50 11      -1.9555770630718e-09     3.0512825072170e-09
 50 12      -4.8915682692611e-09     4.2074572553838e-09
 50 13      -1.7026758935976e-10     5.6413342043319e-10
 50 14      -3.8838512087680e-09     3.9684496899474e-09
 50 15      -3.0490337570329e-09    -3.5282904047226e-09
 50 16      -1.8971931485491e-09    -6.4596589397789e-09
 50 17      -2.5295430809292e-10    -3.1465273707216e-09
 50 18       2.1947755189829e-09    -3.3947906394881e-09
 50 19       6.6206228916200e-10     1.3576405901485e-09
 50 20       1.2773093846822e-09    -1.0086561546524e-09
 50 21      -4.3697916101375e-10    -5.3898142224291e-10
 50 22       3.5825474488238e-10     3.0170163657732e-10
 50 23      -3.0378135246821e-09    -6.3639182079025e-09
 50 24       8.3124934840403e-09    -1.4563232359815e-09
 50 25       5.3780044139463e-09     1.7429897742846e-09
 50 26      -6.7214956344855e-09    -1.6133118325400e-09
 50 27       5.6113427724852e-09    -1.4216727456153e-09
 50 28      -2.0922102396782e-09     5.4986866412794e-09
 50 29       6.3147082859021e-09     3.0344993163537e-09
 50 30       4.2425074423667e-09     6.7225243505857e-09
 50 31      -3.1518337596716e-09     5.7855602879645e-09
 50 32      -6.6939294456875e-10     1.1767483649713e-09
 50 33      -3.0300417826305e-09    -1.7522904089579e-09
 50 34      -1.9204546458864e-09    -1.7002427645400e-09
 50 35       6.9354718129024e-10     2.3049804355292e-10
 50 36      -3.0362923208234e-10    -3.0311150509700e-10
 50 37      -9.9574755576539e-10     3.2345809998782e-11
 50 38      -2.6601269045500e-09    -5.9795867661078e-09
 50 39      -5.5532969740416e-09     7.7635981312849e-09
 50 40       4.0046890626664e-09     5.9280064810657e-09
 50 41      -6.5137068091209e-09    -4.5022268223689e-09
 50 42       5.0763025248665e-09    -3.3577382080679e-09
 50 43      -7.7073543381018e-10    -1.9339244133287e-09
 50 44      -8.5197975161489e-10    -7.6939356709894e-10
 50 45      -3.3320042355612e-09     4.1689159428257e-09
 50 46      -3.8414086548945e-09     1.2722708184748e-09
 50 47      -5.9470910190094e-09    -1.0668783385838e-08
 50 48       7.7444006398257e-10    -7.5627617628542e-10
 50 49       2.4418763690074e-09    -5.2696237620849e-09
 50 50       3.4731996729948e-09     1.6710556393342e-09
 51  1       1.4914300448385e-09     5.0606222354238e-09
 51  2      -7.7441945400345e-09     1.2572366299706e-09
 51  3      -4.1527295566760e-09    -6.1261652169780e-09
 51  4       2.5446507066086e-09     1.3060313732387e-09
 51  5      -4.9778243262648e-09    -4.7239028257713e-09
 51  6       2.1791750693429e-10    -3.9984675469935e-09
 51  7      -2.3317928728450e-09     1.2964008242186e-09
 51  8       1.1380557152003e-10     4.9641681107267e-09
 51  9      -5.4204882430745e-10    -4.2660731043335e-09
 51 10       3.1481845940311e-09    -2.0878146462952e-09
 51 11      -2.6580305186177e-09     8.1460168949157e-10
 51 12      -4.5969659241170e-09     1.3411507763756e-09
 51 13      -1.0376805576950e-08    -1.2724237698654e-09
 51 14       2.1696409090486e-09     2.0061296788936e-09
 51 15      -3.5363044579711e-10    -4.5060515676302e-10
 51 16      -8.3228105773224e-10    -1.2798827645462e-09
 51 17       1.4246568186683e-09     1.0348558388528e-10
 51 18       3.6739735577357e-10    -1.1082319150643e-09
 51 19       1.0112500499684e-09    -5.7472278366270e-10
 51 20       1.6741982294033e-10     9.0704974554986e-10
 51 21       1.1941902216435e-09    -8.9765059181320e-10
 51 22      -1.4516885195473e-09    -2.0815015971212e-09
 51 23      -3.0458116368911e-09     1.8442721513922e-09
 51 24       2.2760217722829e-09    -6.0102120309257e-09
 51 25       7.6073054754437e-09    -2.9150096150878e-09
 51 26      -5.7004912674865e-10    -3.5733975954080e-09
 51 27       4.9936596409977e-09    -7.1030793318999e-09
 51 28       2.5719349223981e-09     6.1653657136068e-09
 51 29      -1.8993063072259e-09     1.0237378832242e-09
 51 30       2.0272081853492e-09     4.6287234771580e-09
 51 31      -1.2810191635233e-09     7.4550823449047e-09
 51 32       1.2665263593825e-09     2.2360713000479e-09
 51 33      -2.4266669524030e-09     2.1587506852813e-09
 51 34      -5.4696695663659e-09    -4.1477785077193e-10
 51 35       1.5076527016411e-09     1.6348609268069e-09
 51 36      -7.1260198164677e-09     3.8724950950480e-10
 51 37      -2.5288795931266e-09    -5.9487023560965e-09
 51 38       2.2310181862253e-09    -4.7320016034487e-09
 51 39       3.8101774963512e-09    -8.3335633949122e-10
 51 40      -1.4921449033045e-09    -1.9502858739374e-09
 51 41       1.8788172879873e-09     2.0678255855269e-09
 51 42       8.6702067279396e-10     4.1577574745900e-09
 51 43      -6.6048892954933e-09     2.3058878091847e-09
 51 44       5.7208139182250e-10     1.5901658023229e-10
 51 45      -8.3424631059096e-09    -4.7181268608062e-09
 51 46       1.1623288526805e-10     8.8500043447401e-10
 51 47       3.8802211413101e-09    -1.7795056403911e-09
 51 48       3.2287973235246e-09     1.6343159080206e-09
 51 49      -2.3715383442120e-09    -2.0674288275143e-09
 51 50      -3.2065263631390e-09     3.6969774350377e-09
 51 51      -5.9890517611899e-10     4.6254309777766e-09
 52  1      -7.7139339285542e-10    -6.6678401491075e-09
 52  2       2.7344403662091e-09     3.0635941156109e-09
 52  3       3.8769005237529e-09    -9.2637684743713e-10
 52  4       1.8247828724013e-09     2.1513760515319e-09
 52  5       1.6354622639033e-09    -7.0410447838959e-10
 52  6      -6.9668247722421e-09    -1.1271077378987e-09
 52  7      -3.8529397656741e-09    -2.1058303146503e-09
 52  8      -9.5614711178048e-10    -1.3905381172569e-09
 52  9      -3.3859280065962e-09    -4.0089218249318e-09
 52 10      -1.3380954361601e-09    -1.6272314823349e-09
 52 11       3.7023862110890e-10     5.3795161039941e-10
 52 12      -1.8231395981029e-09    -4.3114995376514e-09
 52 13      -1.9239853476538e-09     2.0516348468968e-09
 52 14       4.6210127351652e-09    -3.3120302545569e-10
 52 15       2.5401726199277e-09     2.4505555812785e-09
 52 16       1.1712542697797e-09     3.1973256803682e-10
 52 17       8.6538160201263e-10     1.8867488949356e-09
 52 18      -2.2556903621050e-09     3.3410553686124e-10
 52 19       3.3134310021454e-10     5.5340924737052e-10
 52 20       2.3002109062848e-09    -2.5815791666862e-09
 52 21       1.3628284889660e-10    -4.0775389260949e-10
 52 22      -1.5326454471980e-09     2.3968063494126e-09
 52 23       6.1591596713216e-09     1.5569879984713e-09
 52 24       1.0821682688652e-09     1.6960884999733e-09
 52 25       4.2147395724012e-09    -2.9787281806050e-09
 52 26      -5.9633560211472e-09    -2.0381246320534e-09
 52 27       5.2356606046404e-10    -3.3078623156858e-09
 52 28       7.7238628466586e-10     1.5710178583332e-09
 52 29      -6.7649752933914e-09    -3.2510330037428e-09
 52 30      -1.4915263241943e-09     1.4811122813492e-09
 52 31      -1.0482194726229e-10    -8.5687038458153e-10
 52 32       2.2993303528058e-09    -5.5090515436712e-09
 52 33       1.6863378890765e-10    -1.7994046674988e-10
 52 34       4.3067519219621e-09    -1.2545908766448e-09
 52 35       6.2550762472985e-09     5.8135497489574e-09
 52 36       2.6537974120828e-10     3.9779614802515e-09
 52 37      -8.2634074594166e-09     1.3548255780080e-09
 52 38      -1.8360459329976e-09    -7.7211030571920e-10
 52 39      -1.4377898135836e-09    -2.0895901691572e-09
 52 40      -1.0301366376824e-08    -1.7330897328148e-09
 52 41      -2.8957630677527e-09    -3.3388197399074e-09
 52 42      -1.8600584800238e-09    -6.2585558831948e-09
 52 43       5.0877799271449e-09    -1.8245405573719e-09
 52 44      -1.8404129556876e-09     5.0277000037895e-10
 52 45       1.1706919523778e-09    -1.5650571745203e-09
 52 46       7.2907559653527e-10     4.4452449737484e-09
 52 47      -3.1180791904583e-09     6.0948257354395e-09
 52 48       2.3507316750626e-09     2.3983213330438e-09
 52 49      -6.3451828555140e-09     6.4197564619785e-09
 52 50      -4.3012129754376e-09    -7.6262202392250e-11
 52 51      -5.7197741780059e-09    -2.2546928254198e-09
 52 52      -1.6846826688857e-09    -3.0578829972989e-09
 53  1       2.0061301902808e-09     1.0478637434191e-09
 53  2       5.0864691631735e-09    -1.1862618678972e-09
 53  3       3.4838080993737e-10     7.5079990511541e-10
 53  4       3.1532565181253e-09     5.3443266447623e-10
 53  5      -5.6782608343922e-10    -4.2852279656243e-09
 53  6       1.2195869630580e-09     1.9409704702324e-10
 53  7       3.3558951677787e-10    -6.8708806172548e-09
 53  8       2.0072789552548e-09     4.1909073140346e-11
 53  9      -1.5162555725156e-09    -3.1417178700904e-09
 53 10       1.1322708755657e-08    -3.0340291253750e-09
 53 11       5.1367906132747e-10     4.1366527109512e-10
 53 12       4.3233097188738e-10    -4.3238841344573e-09
 53 13       2.0676055694758e-09     1.5546353443568e-09
 53 14       3.6705708333001e-09    -1.1648696019378e-09
 53 15       4.1248366613397e-09     4.6733908568540e-09
 53 16      -1.9155822201597e-10     3.9126037345152e-09
 53 17      -3.0502789324644e-09     1.1707037320548e-09
 53 18       5.0057512339904e-09     2.4339801226511e-09
 53 19       5.2446835756639e-09    -2.5472469435813e-09
 53 20      -9.4034336724156e-10    -4.7361151836037e-10
 53 21      -2.6934352536537e-09     3.5898727652689e-09
 53 22      -5.6651042245447e-10     4.8285010968072e-09
 53 23       3.7757064136601e-09    -2.8440644206617e-09
 53 24      -5.0510278164915e-09     5.9625016214014e-09
 53 25       8.3783533381285e-10    -6.3099376497167e-09
 53 26      -1.3801438105621e-09     1.6424004483106e-09
 53 27       8.6234508657827e-10    -1.1483853977431e-09
 53 28       3.1519814267392e-10     3.3957431745079e-09
 53 29      -7.4426825398458e-09    -1.2746079435493e-09
 53 30      -4.5621610281625e-09    -6.4611602112155e-09
 53 31      -4.9118638541765e-09     3.0546739872457e-09
 53 32       1.6695907673438e-09    -2.3361797782852e-09
 53 33      -3.7404520187637e-10     1.2963385265173e-09
 53 34      -4.9039439629928e-09    -7.7092627653803e-09
 53 35       2.0046452112745e-09    -4.3729344535102e-09
 53 36       2.6409041754048e-09     2.4893271176317e-09
 53 37      -1.0082557002450e-09    -2.0888115891006e-10
 53 38       9.4181795176306e-10    -1.3892154916802e-09
 53 39      -3.6826279625858e-09    -2.0901700818887e-09
 53 40      -7.6078325876158e-10    -2.2793863401177e-09
 53 41       8.4542455519377e-09    -5.7789643486253e-09
 53 42       3.4313134365669e-09     2.0374174583005e-09
 53 43      -6.4361330057269e-10     4.2904876743246e-09
 53 44       1.4609793905181e-09    -1.2337833138299e-09
 53 45      -6.7897538116249e-09     3.6215618054495e-09
 53 46      -2.7208236537176e-09    -5.1727773784511e-09
 53 47      -9.6867407829384e-10     4.8098477461919e-09
 53 48      -2.9100145578973e-09    -3.5994306179431e-09
 53 49      -1.5334102270295e-09    -3.6455072143863e-09
 53 50       9.8077265619916e-09     1.0855575834412e-09
 53 51       2.7610838979025e-09     1.5660743356886e-09
 53 52       5.5816111360588e-09     1.5104080942985e-09
 53 53       4.2812904142093e-09     4.0318072600655e-09
 54  1      -1.5739626560751e-09     2.4274469189158e-09
 54  2       7.6981797349274e-10    -1.4275438111186e-09
 54  3       6.1313500985092e-09     1.5344243499935e-09
 54  4      -2.1342864119696e-09    -5.2803403866752e-09
 54  5      -2.6100470438486e-10    -2.8653228488775e-09
 54  6       2.8533350309811e-09    -1.5887437540392e-09
 54  7       2.4257382493571e-09    -1.3776564242524e-09
 54  8       2.5327033924856e-09    -2.9288811050477e-09
 54  9       3.0126699357314e-09     5.8148996616236e-09
 54 10       1.5842402272941e-09    -1.7178421897856e-09
 54 11       3.8635187405668e-09     9.6959760261973e-10
 54 12      -2.2273580755966e-10    -2.4143342263818e-09
 54 13       4.7443774870196e-09    -7.0035543684385e-10
 54 14      -2.2655814794292e-09     2.2816757399841e-10
 54 15       3.2369841229345e-09    -3.8233907610915e-09
 54 16      -3.9363727229150e-09     2.5141617466052e-11
 54 17       6.3601411984662e-10     5.8463088550047e-09
 54 18       1.3697930382198e-09    -8.8545794807330e-10
 54 19       7.0982108966300e-09    -1.3955551442869e-09
 54 20       2.3384269642412e-10    -5.6545956980208e-11
 54 21      -3.6855242150698e-09     3.1784506997062e-09
 54 22      -3.6042893970947e-09     2.8711217744788e-09
 54 23      -6.5921602178068e-10    -8.7023832523849e-10
 54 24       1.7523619995078e-09     5.8922196952723e-09
 54 25      -4.8812121517294e-09    -1.4570611249966e-09
 54 26       2.3957698709239e-09    -2.9510572688848e-09
 54 27      -9.8935713799091e-10     4.4557193115750e-09
 54 28      -1.6470476277574e-09    -1.6159133398131e-09
 54 29      -2.6766320508663e-09    -1.0802810731115e-10
 54 30       2.7420383671320e-09     2.4557038998485e-10
 54 31       5.7593097906322e-10     3.8920108286163e-09
 54 32      -1.9441052253090e-09     7.9222606681625e-10
 54 33      -3.9063866761818e-09     8.5470712330051e-10
 54 34      -9.0533803930627e-09    -3.0344362677027e-09
 54 35       7.8335459254849e-10    -8.8232935722218e-09
 54 36       1.9564849885976e-09    -6.1916616137456e-09
 54 37       2.0430930457699e-09     1.2367887400234e-09
 54 38       4.1903728223354e-10    -6.7130108164726e-10
 54 39       6.3152812873096e-09    -1.5483916280675e-09
 54 40       3.0877948776274e-09    -8.9898239820872e-11
 54 41       6.5476175806339e-09     3.7358024668099e-09
 54 42       6.5322182722719e-09     6.1907943011987e-09
 54 43      -9.8525646273129e-10     3.2981969667401e-09
 54 44      -1.8519860555582e-09     3.8778833185457e-09
 54 45      -2.1233608937682e-09    -4.6384353754577e-09
 54 46       1.4286540938685e-09    -4.0633872600637e-09
 54 47      -3.9751016987692e-09     3.9141133726918e-09
 54 48       2.2930517393958e-09     8.8765709406136e-10
 54 49      -2.9458920401556e-10    -6.2735491598145e-10
 54 50      -1.4928664823151e-09    -6.1454993892977e-10
 54 51       4.7713953231945e-09     2.0476186991309e-09
 54 52       1.4596090839123e-09    -2.8190746802622e-09
 54 53      -2.2713533371402e-09     2.2848935531713e-09
 54 54      -6.6055552224927e-09     3.3468474279591e-09
 55  1      -1.4736694982502e-09     3.1851237942046e-09
 55  2      -1.1210490219596e-09    -1.3793297013615e-09
 55  3       6.4527412796286e-09     2.2776504988985e-09
 55  4      -9.7195557670742e-10     2.1581626916193e-09
 55  5       5.6375669187013e-09     2.7382506183057e-09
 55  6      -2.3288939542495e-09    -6.8080945895137e-10
 55  7       1.4375948653729e-09     3.0937542265506e-09
 55  8      -2.9833895386771e-09     3.0450987652454e-10
 55  9       5.0220996167936e-10     2.4256100305502e-09
 55 10      -5.1249612822789e-10     3.1905886365784e-09
 55 11       8.2891278650236e-10     3.8596208796898e-09
 55 12       1.7389615102535e-09     1.3376661780630e-09
 55 13       4.7705441812583e-10    -5.0366234387663e-10
 55 14       3.4521339768486e-10    -1.3547642465530e-09
 55 15      -1.3377368653300e-09    -4.8374338020152e-09
 55 16      -3.2701484211065e-09    -1.1264095865669e-10
 55 17      -1.5837463890682e-09    -6.3206875851242e-10
 55 18      -1.2424740872140e-09     7.7019327372591e-09
 55 19      -4.2240376588918e-10     7.6981748956711e-10
 55 20      -1.4625765346899e-09     8.8912305446067e-11
 55 21       6.9834036764839e-10    -1.4747513170893e-09
 55 22       2.5261366185941e-09    -3.4848582097244e-09
 55 23       6.3637037499148e-10     4.7640307297556e-09
 55 24       4.8057050272199e-09     4.3283872539198e-09
 55 25      -4.6812099895857e-09     1.7822783421440e-09
 55 26      -3.3011476567446e-09    -1.1144681678592e-09
 55 27      -3.8082524752054e-09     3.2993259298612e-09
 55 28       6.6620702181054e-10     8.2011090996241e-11
 55 29       1.5682219962404e-09    -6.5889969306571e-10
 55 30       3.9222656519678e-09    -1.5199914183950e-09
 55 31       4.0119768360854e-10     1.6602448752511e-10
 55 32      -9.8596764055667e-10    -5.1073570187320e-10
 55 33       3.6313636200213e-09    -8.3232753183368e-10
 55 34      -1.6349640508880e-09     1.7403348845086e-09
 55 35       2.2500992610466e-09    -2.5025928828119e-09
 55 36       1.5235025876553e-09     4.2383861208401e-09
 55 37      -3.5988894035586e-09     4.8517402706242e-09
 55 38      -6.0551859535360e-09     7.2385270083902e-10
 55 39      -1.8850848021881e-09    -5.0868747076715e-09
 55 40       2.3050888457023e-09    -5.6385885067554e-09
 55 41       5.2577878777964e-09    -1.2251303818571e-09
 55 42       3.3405920225625e-09    -1.3980848543466e-09
 55 43       9.2979107532316e-10     6.0079596888163e-10
 55 44       8.7872176303978e-09    -1.8588448517248e-09
 55 45       6.8303237913599e-10     4.5371792138320e-09
 55 46      -4.4236664198091e-09    -1.8623982559483e-09
 55 47       3.4084674089240e-09    -1.3990954734902e-09
 55 48      -2.9440852199370e-09    -4.4159663087563e-10
 55 49       1.7229401951177e-09    -2.2899602604388e-09
 55 50      -3.6249795824231e-09     7.4636064497777e-10
 55 51       6.5224133944780e-10     4.0793502388572e-09
 55 52      -4.4697893440910e-09    -4.1802018119404e-09
 55 53       6.1864330212906e-10     1.9029907846758e-09
 55 54      -3.7545619982750e-09    -6.3414691708566e-09
 55 55       1.0195225844565e-09    -6.9523848701069e-09
 56  1       2.4114120031843e-09     1.9924255003546e-09
 56  2      -4.5544506127607e-09     2.7251730640227e-09
 56  3      -1.4333031458981e-09     2.2659305518927e-09
 56  4      -2.0536100177511e-09     5.0725574312992e-09
 56  5       1.5881485390426e-09     1.6462283583928e-09
 56  6      -6.5037460654128e-09     1.5900361219328e-09
 56  7       2.7711063107419e-09     8.2191283543302e-10
 56  8      -2.6451032608421e-09    -5.0199654895505e-09
 56  9       2.7517194190656e-09     1.9774183992137e-09
 56 10      -4.7045498385520e-09     1.8575874559540e-09
 56 11      -7.6070311059376e-10     4.6993744439357e-09
 56 12      -9.2703194393576e-10     4.3536181090939e-09
 56 13       1.5048563776724e-09     5.5751791576010e-09
 56 14      -1.9161156201221e-09     2.9276178286064e-09
 56 15      -3.4328742047349e-09     7.6804960537211e-10
 56 16       1.0239306335695e-09    -3.0298106382498e-09
 56 17      -7.8805394917720e-09    -9.7025173675378e-10
 56 18      -3.7094195791166e-09     2.0176200753961e-09
 56 19      -2.1951813366854e-09    -2.4192577384645e-10
 56 20       4.1157683560000e-09    -2.1960527144241e-09
 56 21       1.1963175124290e-09    -2.4584352112881e-09
 56 22       2.7786530968577e-10    -5.9024845323719e-10
 56 23       8.8642856148816e-10     3.6002750814547e-09
 56 24       6.1362553809676e-10    -1.5689398783255e-09
 56 25      -2.4755888403055e-09     1.3100639507471e-09
 56 26       1.4103207785013e-09    -4.6898046442162e-09
 56 27       1.7244058576350e-09     3.2310666923228e-09
 56 28      -1.8538630212842e-09     7.3587946447939e-10
 56 29       3.8153123422332e-09    -1.0306721990311e-09
 56 30      -9.8439545939569e-10     2.4954814150031e-09
 56 31      -8.9101118579113e-10    -5.8681210694010e-09
 56 32       2.4988822647248e-09    -3.0007557000638e-09
 56 33       6.0407624646715e-09     1.2520881388955e-09
 56 34       1.8469192515024e-09     1.5877401324897e-09
 56 35      -2.3649609809787e-09    -9.5919232379430e-10
 56 36       3.2850547988322e-09    -2.0344151023921e-09
 56 37       3.0062482640469e-09     4.0924094382741e-09
 56 38       2.5614718317607e-09     3.4742136067508e-09
 56 39      -8.1575663784765e-10    -3.2046977184733e-09
 56 40       2.2050947760229e-09     2.4711848471434e-09
 56 41       1.1015612913498e-10     1.4604028258216e-09
 56 42      -3.4889621210121e-09    -9.1647764978160e-10
 56 43      -3.2624683423172e-10    -3.4651568333760e-09
 56 44       1.7026873473020e-09     2.5583179858959e-09
 56 45       4.4921800405832e-09    -4.9824415357772e-10
 56 46       3.5381850964843e-09    -4.4946256454754e-09
 56 47       7.9292132339927e-09     1.6181956938713e-09
 56 48      -1.0676617361230e-09    -3.8205001748415e-09
 56 49       7.8062702402206e-09     6.7264049314370e-09
 56 50      -3.7281310728835e-09     2.0609975188896e-09
 56 51       2.0872465219905e-09    -2.2104224180283e-10
 56 52      -3.9912307083743e-09    -2.7632225309492e-09
 56 53      -9.6475581581463e-09     4.5894376295419e-10
 56 54      -7.4167193149598e-09    -8.6644170691660e-10
 56 55      -5.7508150788136e-10    -3.2925445506838e-09
 56 56      -1.5113753923742e-11    -1.1422727173760e-10
 57  1       3.7858300431655e-09    -1.5236616615035e-09
 57  2      -2.2988550199329e-09    -1.1449457395912e-09
 57  3      -5.0501514458786e-09     4.6704091124303e-09
 57  4      -6.2818662495175e-09    -1.9278410615986e-09
 57  5      -5.3827294001871e-09     7.2469089015745e-10
 57  6      -3.2923866361110e-10    -1.4919385710711e-10
 57  7      -1.0380978112822e-09     8.7142300181608e-10
 57  8       3.4248449248397e-09     8.7531699587413e-09
 57  9      -7.4733270683956e-10    -3.6558094632295e-09
 57 10      -2.4733720423456e-09     3.2593203234946e-09
 57 11      -4.7840344880337e-09    -6.9350226693258e-09
 57 12       4.5255791254286e-09     6.0745710489161e-09
 57 13       1.8294268332172e-09    -1.7264794491258e-09
 57 14      -1.2330257931601e-09     6.3497784700185e-09
 57 15      -1.4245496084568e-10     4.1180761003337e-09
 57 16      -6.7182531446626e-10    -4.0530936738161e-09
 57 17      -1.5461330973618e-09    -3.2548142478138e-10
 57 18       1.6462523395932e-09    -7.0213024360442e-10
 57 19      -3.5557917441632e-09     2.9672356163265e-09
 57 20       2.3311041749274e-09     8.7784668342705e-10
 57 21       2.5809139878264e-10    -6.4089184383658e-10
 57 22       1.3454792131441e-09    -1.4758781006406e-09
 57 23      -1.9270797503705e-09    -6.4201283039924e-10
 57 24      -2.0602694336023e-09    -3.4216793968193e-09
 57 25       6.9648169564588e-09    -3.1334454302788e-09
 57 26      -1.8764664471588e-09    -4.5633312564368e-09
 57 27       7.1851264462683e-10    -2.4944676148035e-10
 57 28      -3.0543860388349e-09    -2.2240318072910e-09
 57 29       1.1185714732819e-10    -7.8140110161020e-10
 57 30       6.3596785298660e-09     3.3049362444973e-09
 57 31      -3.2349746820056e-10    -2.1023442970249e-09
 57 32       1.1970848402692e-09    -7.0980062757003e-10
 57 33       1.6701182752421e-09     3.2201338344110e-09
 57 34      -2.6143884004035e-09     3.6213917765622e-09
 57 35      -1.3869006405996e-09    -3.3571256168329e-09
 57 36      -1.8196033499150e-09    -6.9165484423391e-09
 57 37       2.6461854789468e-09     1.6293150214963e-09
 57 38       5.5957552877854e-09     2.9165497092107e-09
 57 39       2.5145075326111e-09     1.2662901261604e-09
 57 40       1.3691100790418e-09     8.3907354095650e-10
 57 41      -1.5894591598308e-09     1.9736354472194e-09
 57 42      -7.4981791120918e-09     1.7983884407777e-09
 57 43      -2.3776878241452e-09    -7.2925511840184e-09
 57 44       1.9656620655046e-09    -2.7049183065381e-11
 57 45      -1.3483517846337e-09     5.4236990929883e-09
 57 46      -4.5473439493749e-09     3.3249372960889e-09
 57 47       5.9799075583844e-10    -1.4128639510006e-09
 57 48      -4.9126758421408e-10     4.9904928228352e-09
 57 49      -4.5637852371459e-10    -9.5910141442694e-10
 57 50      -1.1656047074401e-09    -5.1561602862390e-09
 57 51      -1.6971864901616e-09    -2.5170678431031e-09
 57 52       2.1866264548617e-09    -8.4492338610383e-11
 57 53       2.7832424985761e-09    -2.8269211438388e-09
 57 54      -5.4059404294107e-09     3.2138222657506e-09
 57 55       3.2121689363204e-09     1.2390544015639e-09
 57 56       8.3322743474201e-11     3.3174722932147e-09
 57 57      -1.6729071833706e-09    -1.1449654058183e-09
 58  1      -6.2623627482278e-10     1.4392835060351e-10
 58  2       3.5282446404428e-10     3.9581684240432e-09
 58  3      -2.5287160693305e-09    -5.4665089547261e-09
 58  4      -2.2059752514831e-09    -1.2232293433256e-09
 58  5       2.1227669793042e-09    -1.8707030680332e-09
 58  6      -1.9905325591108e-10     1.0809849653336e-09
 58  7      -5.5198070317504e-09     3.8069750174775e-09
 58  8       5.5205111909704e-10     4.9041805073825e-09
 58  9      -4.6104335436544e-09    -5.8020077095422e-09
 58 10      -3.5793525080862e-09    -2.8525826038587e-09
 58 11      -4.0388245019090e-09    -4.1515996341987e-09
 58 12       8.3786211233468e-10    -4.6300547598760e-10
 58 13      -2.6356078839142e-09    -1.9732738321514e-09
 58 14       3.5173987834895e-09    -3.5927599706856e-09
 58 15       9.5027949424198e-10    -5.4092173445906e-10
 58 16       3.5485141153789e-09    -3.6761904716922e-09
 58 17       5.9646328982665e-09     2.1394996370554e-09
 58 18       3.8957959756790e-09    -1.2076940419707e-09
 58 19       1.8627786420323e-09     7.3359195968359e-11
 58 20      -7.6959008450333e-10     1.5134988171918e-09
 58 21      -1.4741565990029e-09     4.7087158987616e-09
 58 22       2.3999262058261e-09    -4.4637619475148e-09
 58 23       1.6111070808819e-10     6.8828529439695e-10
 58 24      -3.4540000587686e-09    -2.3502433285639e-09
 58 25       2.3094374654505e-09    -2.9584574723138e-09
 58 26       3.1638223722068e-10    -1.5607288416307e-10
 58 27      -2.7146826013878e-09    -3.8683054114015e-09
 58 28      -2.4922088266420e-09    -2.7066146365356e-09
 58 29       2.4208281493644e-09    -2.0604945053278e-09
 58 30       3.4207498229559e-09     3.2658296754600e-09
 58 31      -3.3132958570307e-09     4.7145031088038e-10
 58 32       3.3645966408053e-09     7.1755440459426e-10
 58 33       1.1806787568647e-09     7.0835880064444e-10
 58 34       4.6719036960813e-10     2.4625371047111e-09
 58 35      -2.3302085893804e-09     8.7001618806325e-10
 58 36      -3.5560752645856e-09    -2.4275582094286e-09
 58 37       2.2214574556494e-09    -2.3932123180617e-09
 58 38      -5.1912815655694e-09     1.2796055790316e-09
 58 39       2.9312199396810e-10    -1.5292186952071e-09
 58 40       1.5051443417321e-09    -3.4272449305334e-09
 58 41       1.0335002741833e-09     3.0315215756208e-09
 58 42       1.2444856683159e-09    -1.1444464189104e-09
 58 43       2.4377218093659e-10    -1.9604839899299e-09
 58 44       5.1628216647741e-09     7.9912647541715e-10
 58 45      -6.0811956470579e-10     4.1443305078768e-09
 58 46       2.5928509271928e-10     2.6812523343715e-09
 58 47       4.3244179860327e-10     3.6510410006169e-10
 58 48      -1.0543260558343e-09    -3.1420520568433e-09
 58 49       1.3624358756464e-09     7.0236108086077e-10
 58 50      -1.1768850179789e-09     8.4659739012030e-09
 58 51      -3.8037413022945e-10    -3.0677026261215e-09
 58 52       5.3643496239156e-10     5.6001623535623e-09
 58 53      -4.5167235449090e-09    -2.3812556842826e-09
 58 54      -2.9825305040310e-09    -4.8030321490315e-10
 58 55       1.2783036904694e-09    -3.4866708199580e-09
 58 56      -8.1098974568956e-10    -1.0654070559217e-10
 58 57      -1.0786717396604e-09     1.2584210869939e-09
 58 58       1.4784804702652e-09     1.6876353893423e-09
 59  1      -3.4537622303861e-09    -2.1306846091576e-09
 59  2       4.1357897899241e-09     1.5640051409897e-09
 59  3      -7.6401759265679e-10    -5.2275092844724e-09
 59  4       3.7256694094492e-09     1.3202012005367e-09
 59  5       1.6331145116265e-09    -4.0944024728247e-09
 59  6      -6.3545322837761e-09    -1.9701016116446e-09
 59  7      -2.7375463032439e-09     2.1605722583629e-09
 59  8       1.9317660689893e-09     9.0281324013748e-11
 59  9      -2.5511104459987e-09    -8.6426887287915e-11
 59 10       3.6921551142942e-09    -4.1387670974222e-09
 59 11      -9.3613832737069e-10     8.7001076913556e-10
 59 12       2.1601742234925e-09    -3.9278766913737e-09
 59 13      -6.3570589796740e-09    -5.6045041061192e-10
 59 14       9.5044611168460e-10    -5.9437685038612e-09
 59 15      -2.9912633898874e-10    -4.1119211041544e-09
 59 16      -8.4375044790566e-10    -9.1059902743833e-10
 59 17       3.1947084585892e-09    -9.6344858175021e-10
 59 18       4.1298715843269e-09     5.7307171334530e-10
 59 19       1.5975796186138e-10    -3.4354753576787e-09
 59 20      -2.7658138151519e-09    -1.8387663271655e-09
 59 21       5.9364175403920e-09     8.3030025640372e-10
 59 22       1.5360316387063e-09    -4.0732019781404e-09
 59 23       4.7852466131181e-09     2.7119917308639e-09
 59 24       1.5678283585469e-09     2.2635833283148e-10
 59 25       1.0635299020468e-09    -9.1326372179555e-10
 59 26      -1.6165583977579e-10     9.7011051139577e-09
 59 27      -1.9089311401416e-09    -4.7506459527177e-10
 59 28       4.6820441691500e-10    -4.8896948782894e-10
 59 29      -3.4421809131039e-09    -5.6679246383011e-10
 59 30      -4.3473828367447e-09    -1.0534422687200e-09
 59 31      -2.8682301168950e-09     2.5753917313273e-09
 59 32       7.6946206056532e-10    -1.5963311287980e-10
 59 33      -4.6592853503229e-10    -1.9584042487374e-10
 59 34       2.3214835799632e-09    -1.5444309781316e-09
 59 35       6.6729620810621e-11    -9.4214024134927e-10
 59 36       2.7837300500593e-10     1.9887102489171e-10
 59 37      -2.5770798097521e-11    -3.0436449352494e-09
 59 38      -4.8882769568790e-10     5.2939250549903e-09
 59 39      -1.9438879368409e-09     6.0966206051306e-10
 59 40      -8.4023534921569e-09     2.3610796956570e-09
 59 41      -1.5128981807159e-09     2.0537198357274e-09
 59 42      -2.9065970986794e-09    -1.6908465505044e-09
 59 43      -5.1233635444322e-10    -1.5621201662354e-09
 59 44       6.2191224728412e-09    -2.3467680007594e-09
 59 45       6.0783726923716e-09    -3.7903760927126e-10
 59 46       3.3414932394001e-09     9.4548670613431e-10
 59 47      -7.3359179378728e-10     4.4117070085294e-09
 59 48       3.2600252951701e-09     6.0598904849176e-09
 59 49      -1.7595630626874e-09     4.8013489678923e-09
 59 50      -4.6890791455061e-09     3.0742336204727e-09
 59 51       7.6329498741382e-11     1.0011309465269e-09
 59 52      -7.6424301891241e-09     1.1173400134641e-09
 59 53       2.9351589147018e-11    -3.9835007297801e-09
 59 54      -2.3822201010793e-09    -2.0826066026292e-09
 59 55      -7.5798926237023e-10     2.3443307961066e-09
 59 56       3.5421527317708e-09    -3.2874814541662e-09
 59 57       1.6275413309981e-09    -3.8109280099776e-09
 59 58       2.8833371473614e-09    -2.0479786742311e-09
 59 59       2.6624257472385e-09     2.8181518006543e-10
 60  1       6.6542960444965e-10    -3.2663557788092e-10
 60  2       1.5413972800176e-09    -1.8087731236790e-09
 60  3       1.8191236837109e-09    -7.2416989010206e-11
 60  4       8.2498875395968e-09     6.1637499135359e-10
 60  5      -4.3014929561393e-11    -2.3485269910758e-10
 60  6      -3.4614204476629e-09    -2.5819522399025e-09
 60  7      -2.5285778534103e-10    -2.4243899472137e-09
 60  8       1.6516744947117e-09    -1.0754721452338e-09
 60  9       4.3169363735436e-10     6.4783729309262e-10
 60 10      -6.3787347611985e-11    -1.3661100799751e-09
 60 11       1.9554648928334e-09     4.6055489579647e-09
 60 12      -8.2877101081570e-10    -2.0125952230528e-09
 60 13       4.5334722355393e-10    -1.6317916502169e-10
 60 14      -3.6055029490991e-09    -8.6389795879429e-10
 60 15      -2.3254021577190e-10     1.0692745663178e-10
 60 16      -3.1870988726605e-09    -5.0484803343565e-10
 60 17      -4.1917033520966e-09     1.5777252084699e-09
 60 18      -2.9302918074283e-09    -3.7602580244268e-09
 60 19       2.4841318040195e-09    -1.3580878116698e-09
 60 20      -8.3179721504468e-10     6.6810056229324e-10
 60 21       2.2096509707793e-09    -4.1514753652755e-09
 60 22       3.5677243995169e-09     2.4574363211942e-09
 60 23       7.1795330731269e-09    -2.3027185375088e-09
 60 24      -1.0486699198346e-09     5.6561441955439e-10
 60 25       1.7997194868855e-09     2.2186184813796e-09
 60 26       1.7879405344343e-09     4.4472947197306e-09
 60 27      -4.0366967945797e-09     2.6239508981798e-09
 60 28      -1.2183615247642e-10    -1.8994465448504e-09
 60 29       2.4808550611183e-09     3.8798428116287e-09
 60 30      -4.0769529686672e-09    -2.2478777205238e-09
 60 31       2.7215212926390e-09    -1.8544216339299e-09
 60 32      -9.0775058660115e-11    -1.7239760265231e-10
 60 33      -4.9626609666287e-09     4.9187988975662e-09
 60 34       2.7088368696614e-09    -2.4899420315229e-09
 60 35       2.6636854495413e-09    -6.5201022312841e-10
 60 36       6.9482850358996e-10    -1.2006195402270e-10
 60 37      -2.6867987753328e-09     2.9334724010378e-10
 60 38       1.3544991093057e-09    -5.8552850076768e-10
 60 39      -7.4541774240753e-10    -5.6193874243923e-09
 60 40       2.4953662603584e-10     1.1345361072656e-09
 60 41      -9.0317716575513e-10     4.8454433588315e-11
 60 42       9.0420470981181e-10     2.9314462017647e-09
 60 43       3.4273829489521e-09     7.3021309794583e-10
 60 44       2.4288588304672e-09    -7.4497822995295e-10
 60 45       3.6714219161195e-09    -3.1948158017797e-09
 60 46       2.2436142842598e-09     5.3546265949852e-10
 60 47       3.2039869130934e-10     1.4264492265291e-09
 60 48      -5.1680395135236e-09    -3.7572161372091e-09
 60 49       5.0375551227554e-09    -3.9627370125416e-09
 60 50       2.1662811118015e-09     4.2057828979011e-09
 60 51      -3.2532560173937e-09    -4.7631212472903e-10
 60 52       3.4636942042257e-09     5.5473144403120e-09
 60 53      -1.6595505482682e-09     7.3090593710682e-09
 60 54       4.5894557946865e-09    -2.6734949261411e-09
 60 55       2.1267710765592e-09     2.4494663636967e-09
 60 56      -1.0320641169404e-09    -2.9883845282443e-09
 60 57      -2.1453860545049e-09     1.2633702994462e-10
 60 58      -2.9701663569454e-09     2.0177932668612e-09
 60 59      -2.7101235759762e-09     5.1709054203255e-10
 60 60       3.2905453186745e-09     1.7504630601302e-10
 61  1       1.1077139849412e-09     4.5886557858415e-10
 61  2      -3.6868210419024e-10    -1.7130660831144e-09
 61  3      -8.9084449540269e-10     5.1672928915941e-09
 61  4       1.5377577550004e-09    -1.7296936535786e-09
 61  5       6.5685885632399e-10    -4.2762168550008e-10
 61  6       3.0221835218276e-09    -1.3251202604342e-09
 61  7       1.2097375825946e-09     6.3011899076860e-10
 61  8       9.7426420107579e-10    -1.0862779421460e-09
 61  9       1.0667204492795e-10     4.0592140250977e-09
 61 10       1.2242280349877e-09     2.8481652541782e-10
 61 11       2.8986829175520e-09     3.7827005445484e-09
 61 12      -9.0142642433068e-10    -1.4068731407172e-09
 61 13       3.2945175347767e-09    -1.7287707950322e-09
 61 14      -1.1456671228795e-09     1.6749120752688e-09
 61 15       1.7247909722421e-09     2.0189662251595e-10
 61 16      -2.6132331624055e-09    -5.2902480386466e-10
 61 17      -2.0984499104786e-09     2.4164744022820e-09
 61 18      -4.3908065512901e-09    -2.8011119334574e-09
 61 19       6.5098523911355e-10     2.2937448227127e-09
 61 20       2.5015595677129e-09     2.7986290217181e-09
 61 21      -3.6441264788998e-09     3.8424598109872e-09
 61 22       7.7205306761853e-10     2.3010843992690e-09
 61 23      -4.8837132055137e-09    -4.9287137816442e-10
 61 24       2.2494172710865e-09     1.4551364116625e-09
 61 25       1.2953771219096e-09    -2.1026154819317e-09
 61 26      -1.0631836707274e-10    -4.5249842950620e-09
 61 27      -2.2232164183650e-10     2.7009692665373e-10
 61 28       5.1571803949611e-09    -2.6150271211412e-09
 61 29      -6.7767117355134e-10     3.5881053507125e-09
 61 30       5.2127731824730e-10     1.4657402696310e-09
 61 31       1.3798432935095e-09    -1.1375962599561e-09
 61 32       1.4730210308823e-09     3.2774253226673e-09
 61 33      -1.8581254546017e-09     3.6893726740586e-10
 61 34       3.5399983934824e-10    -1.5487079109724e-09
 61 35      -1.2532923012389e-09     2.0403960658837e-09
 61 36      -7.7819188952025e-10     3.0085312447024e-09
 61 37      -4.5102868141461e-09     2.4539896674551e-10
 61 38      -1.2315320601474e-09    -5.9854305770340e-09
 61 39       2.2293705490141e-09    -3.7766305752657e-09
 61 40       5.1725735774818e-09    -3.5588746632271e-09
 61 41      -8.7818172547103e-10    -3.0724305788815e-09
 61 42       3.0948019565540e-09     2.7294029150591e-09
 61 43       1.3433821857956e-09     3.1038058043352e-09
 61 44       4.9584819958693e-10     5.5255042619515e-09
 61 45       2.1806838175748e-09     2.5638247858332e-09
 61 46      -9.3690682604661e-10     2.3946930953761e-09
 61 47       1.0623890072394e-09     2.8254527275536e-09
 61 48       1.9793537974240e-10     8.9313181651917e-10
 61 49      -1.4406750568378e-10    -6.6434750796672e-10
 61 50      -3.6543265820981e-09     2.0264991539000e-09
 61 51      -6.7430030674259e-10     1.0739552950128e-09
 61 52      -4.6673805652905e-09    -1.3918566032873e-09
 61 53      -3.1849981519770e-09    -5.7812022254748e-09
 61 54       4.0736168895372e-09     7.7636771632796e-10
 61 55      -1.1459981417643e-09    -3.4960992157763e-11
 61 56       2.3131711903410e-09     1.5249326225032e-09
 61 57       6.7201387706362e-09     2.2767509130479e-09
 61 58      -1.5477543827829e-09     6.1338366910015e-09
 61 59      -5.3342517642954e-09    -1.2955909048552e-09
 61 60      -4.7846212444103e-09    -4.3320050534506e-09
 61 61      -2.8290823196118e-09     9.7462571281276e-10
 62  1       9.8857718977372e-10     2.2707078910207e-09
 62  2      -4.8392359439520e-09     4.6298059449561e-09
 62  3       4.0244453713181e-09     1.5100288731877e-09
 62  4      -1.8596286744159e-09    -6.8147112700104e-10
 62  5       3.5732837770703e-09     2.7808491652822e-09
 62  6       1.3889276718401e-09    -4.2391290405847e-09
 62  7      -1.7305698743099e-09     3.6896348589060e-09
 62  8       1.5604424069511e-09     1.3091788999780e-09
 62  9       1.9557912260627e-09    -7.6181094260226e-10
 62 10      -3.5171498574808e-09     5.0012702742505e-09
 62 11       1.4729864932166e-09     3.4837174055725e-09
 62 12       2.2461692673744e-09     1.3593551394871e-09
 62 13       2.8238459600444e-09    -3.8724400025397e-09
 62 14       1.5763424062298e-09     6.1312160946409e-09
 62 15      -1.1242357474074e-09    -8.2136126888747e-10
 62 16       1.1059184973669e-09     7.0386187692333e-11
 62 17       1.2359627296770e-09    -1.8197971475961e-09
 62 18      -1.1211267741741e-09     1.7737428715539e-10
 62 19       9.9688573840163e-10     1.0570219391399e-09
 62 20       1.9399271722329e-09     5.3337170270006e-09
 62 21      -3.7896671867305e-09     1.0628307266792e-09
 62 22      -3.2734730528796e-10    -1.5612386223357e-09
 62 23      -2.8028512571815e-09    -1.3135954641010e-09
 62 24       2.3929351416609e-09     7.9033720119623e-11
 62 25      -2.1165321858802e-09    -1.5426444510510e-09
 62 26      -2.6774499230579e-09     3.4293273959452e-11
 62 27       4.0887657701605e-11     7.8641090498957e-10
 62 28       3.8679041148932e-10    -2.1038625636454e-09
 62 29       1.3640596583794e-09     2.0140004778667e-09
 62 30      -3.7130243323082e-09    -4.9902898962163e-10
 62 31      -7.1332549541772e-10    -3.2474620752948e-09
 62 32       1.4724870220246e-09     4.2236411417345e-09
 62 33      -1.0452125829468e-09    -2.9684926909698e-09
 62 34      -1.5876525556907e-09    -1.9369057709692e-09
 62 35       4.3251606548509e-09    -8.7427612656485e-10
 62 36       8.2162914974435e-10     2.3037170464241e-09
 62 37       3.2358888637287e-09     3.4828119232101e-09
 62 38      -2.4057299685351e-09     2.2973673883535e-09
 62 39       1.9730209911276e-09    -6.4188171538086e-10
 62 40      -1.0294203399443e-09    -3.0776301070344e-09
 62 41      -3.5526640434640e-09    -2.2818596156162e-09
 62 42       1.9250843081519e-09    -4.2380776852196e-09
 62 43      -1.2944163153336e-09    -2.2741184570488e-09
 62 44       1.8295886451959e-09     1.3569600975795e-09
 62 45      -9.3463749766786e-10    -1.8865057138731e-09
 62 46      -1.7629441357699e-09     1.6117150346843e-09
 62 47      -1.9073792511216e-09     3.1176783551770e-09
 62 48      -1.7113847593805e-09     9.0822942429314e-10
 62 49      -4.1286783134057e-09    -1.4831800031999e-09
 62 50      -1.9188420401160e-10     1.1697159421118e-09
 62 51      -4.1638265687811e-09    -5.0511754572188e-09
 62 52       4.1736972816741e-09    -4.6308713160261e-09
 62 53      -1.3528381783730e-09    -2.2753368422350e-09
 62 54       1.8632148026924e-09     3.1678959782461e-09
 62 55       4.3854071995164e-09     2.2436938094034e-10
 62 56      -4.4726598810205e-09     4.9761301963772e-10
 62 57       3.9389240616485e-10    -5.8802520632650e-09
 62 58      -1.2325402902426e-09    -1.8388680986968e-09
 62 59       1.0418177441683e-09    -2.3964156354123e-09
 62 60       1.7910775119565e-09     1.9382690226250e-09
 62 61       2.2682313581963e-09     3.8791217626672e-09
 62 62      -2.0571132151010e-09     7.5557301452860e-10
 63  1      -3.0172662860708e-09     1.9710585819660e-09
 63  2      -7.9379587686211e-10    -3.8501413944814e-10
 63  3      -4.3586531132556e-10    -2.5778454509333e-09
 63  4      -1.8654005571275e-09     3.5166135372331e-09
 63  5      -1.1625197819967e-10    -5.5415983835247e-10
 63  6       6.5599876643145e-10     3.9129438977977e-09
 63  7      -9.8859651875254e-10     3.3412138803778e-09
 63  8      -1.2355463257075e-09     3.3167344175936e-09
 63  9      -8.9330841845785e-11    -4.6713255765208e-09
 63 10      -5.0228926917946e-10     2.9144275262884e-09
 63 11       2.4059836250397e-09     2.6116061037880e-09
 63 12      -3.6691820479424e-10    -4.4875229558752e-10
 63 13      -4.7375615632510e-10     5.4848743097985e-10
 63 14       6.7226877891553e-09    -2.1343935002380e-10
 63 15      -2.1085002080015e-09    -3.3297468627484e-10
 63 16       4.4413393474550e-09     2.2667062388744e-09
 63 17      -4.0168934946913e-10    -4.3801936392727e-09
 63 18      -3.5859170482206e-10     1.0385547469407e-09
 63 19      -3.2805567350900e-09     4.2152755451415e-10
 63 20       1.0221491094499e-09    -1.3184290664833e-09
 63 21       6.9868896759298e-10    -1.3081603732131e-09
 63 22      -1.4874255118018e-09    -6.1676767350998e-10
 63 23       1.0996105743498e-09     5.2463719102817e-10
 63 24      -5.5094521406908e-11    -2.5679978785286e-09
 63 25      -1.9774053806418e-09     3.4289747396051e-09
 63 26      -3.2136197062086e-10    -2.3361284822207e-09
 63 27       1.2368734912287e-09     1.2987342954248e-10
 63 28      -3.0791432330871e-09     2.1153743414724e-09
 63 29       2.6715093669377e-10     1.2268451705602e-09
 63 30      -2.4899435083493e-09    -2.4146908589619e-09
 63 31      -1.6780714950630e-09    -8.7117567978949e-10
 63 32      -3.0090982000075e-09     2.2123182773681e-09
 63 33      -1.9160278447193e-09    -3.5902072695747e-10
 63 34       4.6295538986269e-10    -1.0391634836630e-09
 63 35       1.2972110810548e-09     3.7658504095801e-10
 63 36       7.3441279987790e-11    -3.3293794548863e-09
 63 37       7.6834122689264e-10     3.5583753575063e-09
 63 38       1.1235970872111e-09    -1.0171723787182e-09
 63 39       2.3905470227848e-10     1.0323331905753e-09
 63 40       2.3709606594967e-09     8.1028336252757e-10
 63 41      -2.3830183777772e-10     7.0254143472353e-10
 63 42      -1.8109452865216e-09     8.7954187531096e-10
 63 43      -4.7767575036712e-09     2.8400354125037e-09
 63 44      -5.9443469121594e-09    -2.9005250461178e-09
 63 45      -2.4970375189397e-09    -1.9201484485247e-09
 63 46      -5.7733385708869e-10    -7.4137151516705e-10
 63 47       8.2071978650886e-10    -9.0440001842081e-10
 63 48       5.3858254346918e-09    -1.9986224150239e-09
 63 49       9.0849956860282e-10     1.2751843500828e-09
 63 50       1.1590994584247e-09     2.6292930535093e-10
 63 51       2.6302216479246e-09    -9.9292494037265e-10
 63 52       3.5576785441917e-10     6.2820063008868e-09
 63 53      -3.7004954383942e-09     5.9299400040233e-10
 63 54       3.4540949239834e-09    -4.2581917008833e-09
 63 55      -7.1645456704526e-09     1.3638234642924e-10
 63 56      -4.6903570272922e-10    -6.1129165034761e-09
 63 57       7.6493854286388e-11     1.8654880886597e-09
 63 58      -1.4877833766417e-11    -3.7768657370780e-10
 63 59      -1.6044120199425e-10    -4.4156300875892e-09
 63 60       2.9159518682150e-09    -1.2672562640583e-09
 63 61      -1.2125122668334e-09     2.6183866845466e-09
 63 62      -5.5989594951303e-09     2.0219701688684e-09
 63 63      -1.2408121478844e-09    -1.3158289309398e-10
 64  1       4.3500814237065e-09     9.4819813562854e-10
 64  2      -6.0944931600922e-10     2.7409216879037e-09
 64  3      -1.3281395469697e-09    -1.9993341462115e-09
 64  4      -3.1554723402121e-09     2.8608019601722e-09
 64  5      -2.1730134253170e-09    -3.9994369039217e-09
 64  6      -3.8516277012688e-09     1.1545904411882e-10
 64  7      -1.9232227571539e-10     1.7482031600793e-09
 64  8      -1.0186357198126e-09     8.7912273887081e-10
 64  9      -6.4557573545688e-10    -2.4861031512952e-09
 64 10       6.1054094089918e-10     4.3553885356396e-10
 64 11      -3.5706461895398e-09    -4.6846768707096e-09
 64 12       1.7600320397321e-09     2.8461224680563e-09
 64 13       6.8851158890861e-10     1.0012945546646e-09
 64 14      -1.4374226415786e-09    -1.1691786731834e-09
 64 15      -1.7378011762365e-09    -1.9507920867099e-09
 64 16       1.1964266929004e-09    -1.2063079607100e-09
 64 17      -1.7264931105768e-09    -1.9445729326820e-09
 64 18      -7.3690688001346e-11     1.2343923434713e-09
 64 19       4.4988917264016e-12    -8.1073991086394e-11
 64 20      -3.2086848886740e-09    -2.5317978418145e-09
 64 21       1.4532990837842e-10    -6.8020530985022e-10
 64 22       2.0079247299873e-09     2.9285880539237e-10
 64 23      -2.3640684621652e-09    -4.4506113486195e-10
 64 24      -3.1745494117358e-09    -2.3981086805486e-09
 64 25       7.5240449471539e-10     4.3354661995497e-10
 64 26       7.4078677108996e-10    -1.3998465665545e-09
 64 27       6.5468953890495e-10    -1.9201530648169e-09
 64 28       9.7398450198767e-10     3.6504514851034e-09
 64 29       1.6203263991370e-10    -1.9800384294207e-09
 64 30      -2.1583487783009e-09     1.4379529505802e-10
 64 31       9.0488560638724e-10     9.8751450081512e-10
 64 32      -6.3782491280155e-10     3.0691669931681e-09
 64 33      -1.2789304713461e-09    -1.0311253150817e-09
 64 34       1.4119529327032e-09    -8.9733622900723e-10
 64 35      -6.4896307135992e-09     2.8353838738184e-10
 64 36      -1.2874877721021e-09    -1.8673401047863e-09
 64 37       1.3381536405439e-09    -1.0866556181244e-09
 64 38       2.6951591994175e-09    -2.5007667435860e-09
 64 39      -3.6971379243785e-10    -2.8203036103174e-09
 64 40       4.7907644681215e-09     7.9579076110187e-10
 64 41       1.4194387702209e-09     3.3192986997159e-10
 64 42       1.6650586047680e-09    -9.7885349475094e-11
 64 43       2.0546992546829e-10     1.4289221740626e-09
 64 44      -3.5710588089441e-09     1.5113607187283e-09
 64 45      -1.1396067307038e-09    -1.1943676696018e-09
 64 46       1.5644424433464e-09     3.0118578641408e-10
 64 47      -2.9391960204916e-09    -1.2018329298448e-09
 64 48       9.8819980375572e-10    -2.7757133185469e-09
 64 49       8.2491861322295e-10     1.3553012338526e-09
 64 50      -5.0354364370588e-09    -2.3929246834129e-09
 64 51       8.2415035974925e-10    -1.0549946406981e-10
 64 52       5.3278596093724e-09    -4.7949973815033e-09
 64 53       2.9065404589458e-09     1.9110138570832e-09
 64 54      -2.2160018803989e-10    -1.5850191021691e-09
 64 55       2.8335710397064e-09     1.3971497130263e-09
 64 56       2.6659796274391e-09     4.0792341177408e-09
 64 57      -3.1503933226068e-09    -7.0451537289020e-10
 64 58       3.9159217565024e-10    -3.0446356985392e-10
 64 59      -7.9510067114061e-09     1.6430797225734e-10
 64 60      -1.3180076910394e-09     1.0831617857910e-09
 64 61      -4.8645877421182e-09    -2.9680404566720e-09
 64 62      -9.4471082396016e-10    -3.0695800052744e-09
 64 63       2.9073364334457e-09    -5.3327554948688e-09
 64 64       3.7939739006947e-09    -2.0103690107375e-09
 65  1      -1.3614410120791e-09    -2.3867774781453e-09
 65  2      -5.1202846787107e-10     2.5746622332453e-10
 65  3      -9.4947359278419e-10    -4.7779913232432e-10
 65  4       8.0279825268181e-10    -1.9189976283329e-09
 65  5      -2.3410964160633e-09    -2.2675405366341e-09
 65  6      -1.2131442542478e-10     6.5506493193909e-10
 65  7      -2.5912294336924e-09    -3.4284414789500e-10
 65  8       5.8116437302557e-10     1.7296515391870e-09
 65  9      -9.2277897294090e-12     1.8096952606659e-09
 65 10       1.9085518360684e-09    -8.1094160407471e-10
 65 11      -4.1118164676499e-09    -2.2275126145856e-09
 65 12       2.7758729601364e-10     1.3205784983110e-09
 65 13      -1.2789701415433e-09     9.0999035491100e-10
 65 14      -5.9980139492901e-09    -3.0831007490366e-09
 65 15       1.0015136331100e-09     8.6841255184290e-10
 65 16      -1.6903506370056e-09    -4.9611979361113e-09
 65 17      -2.7384511566437e-09    -3.2824441304816e-09
 65 18      -6.5251307184711e-10    -1.1950369021177e-09
 65 19      -3.3061042204151e-09    -2.2488077158688e-10
 65 20      -2.4075086640570e-09    -6.6882413536181e-10
 65 21       1.9152301945896e-09     2.4309313595709e-10
 65 22       1.6708549199888e-09    -3.1610771930738e-10
 65 23       1.5728021829600e-09     3.9118861549581e-09
 65 24      -5.0795872093124e-10     7.8503215894164e-10
 65 25      -3.6925374847650e-10    -1.2026105811395e-09
 65 26      -5.7318382897828e-10    -8.0443401132791e-10
 65 27      -1.8053908902908e-10    -1.4153695031528e-09
 65 28       1.2645458178822e-09     1.1280900090247e-09
 65 29      -8.4467247145380e-10    -2.2233149989547e-09
 65 30       4.3695136559961e-09    -7.7640751843157e-10
 65 31       1.2042085585696e-09    -7.7207552385011e-10
 65 32      -1.2399931772621e-09     1.5614528248742e-09
 65 33       1.0479168044216e-09    -1.4684656799258e-09
 65 34       1.9110139780725e-09    -1.2158728616334e-09
 65 35      -3.0493104138379e-09     3.5442371897884e-09
 65 36      -1.6263082986773e-09    -2.5770502273025e-09
 65 37       4.3032764757992e-09    -2.3971019927556e-09
 65 38      -4.5444752461100e-10     3.9002902716497e-09
 65 39      -1.8304571794408e-09     1.4670957372026e-09
 65 40      -1.8156264767215e-09     7.5014142454421e-10
 65 41       1.2450102423272e-09    -9.8675996064396e-10
 65 42       2.7112521460739e-09    -3.0953259721868e-09
 65 43       1.5537833676628e-09    -6.7430233494737e-10
 65 44       1.7483305130859e-09     5.7560788951230e-10
 65 45      -3.1394554381020e-10     8.7230618535555e-10
 65 46       2.8276921770245e-09     2.1520844433289e-09
 65 47       7.3592962511212e-10     1.5794474338998e-09
 65 48       1.3797385935860e-09    -1.7054970188666e-09
 65 49       6.9377227627164e-10     1.3874947348298e-09
 65 50      -4.6014621133082e-09     1.2590966937879e-09
 65 51       2.1613406517210e-09    -1.3406231970777e-09
 65 52      -8.3912237951646e-10     2.2525713160307e-09
 65 53      -4.4635709565519e-09     6.7952449994226e-10
 65 54       2.1195898403417e-09     8.9124748977749e-10
 65 55      -2.7134221213406e-09     3.9529501176571e-09
 65 56      -2.8028206850077e-10    -3.8792097370348e-09
 65 57       4.4228122588524e-10    -5.2529935077752e-11
 65 58      -1.5411144234934e-09    -1.3748436479216e-09
 65 59       2.6431729596312e-09    -3.9587260028780e-09
 65 60       2.9949135775480e-09     1.6978035362183e-09
 65 61      -3.2626411300752e-09     3.3661258928265e-09
 65 62       1.2022705576344e-09     1.7272996902881e-09
 65 63      -1.3853064250229e-09    -3.7176877082519e-09
 65 64       1.6521769480865e-09     2.8567274170255e-09
 65 65      -3.5663438435668e-11     1.8503200890899e-09
 66  1      -4.7380770075180e-10    -3.0588144879065e-10
 66  2       1.3234536775783e-09    -4.3114435963056e-10
 66  3       1.6448787432361e-09    -1.1552610725001e-09
 66  4      -5.1603525103034e-10    -3.2124047554778e-09
 66  5       6.0820930336852e-09     3.0688397377116e-09
 66  6       3.0801048514573e-09    -2.1265306848995e-09
 66  7      -1.5167938190302e-10     2.1209148071463e-09
 66  8      -3.2450448050999e-10     4.7873576504632e-10
 66  9       2.1230190955814e-10     5.1384858147751e-09
 66 10      -9.9026778973064e-10    -2.6370539955468e-09
 66 11      -2.0721663101911e-09     9.9395149605793e-10
 66 12       1.2813300281271e-09    -3.0028265015639e-09
 66 13      -3.5516229600811e-09     1.9366093331955e-09
 66 14      -2.9509007285633e-09    -7.4681892357405e-10
 66 15       2.4111225050813e-09    -3.4708071626453e-09
 66 16      -1.9493547250114e-09     1.9084284131756e-10
 66 17      -1.7930742907541e-10    -4.1765507272146e-10
 66 18      -4.6719408045542e-10    -2.5390155448533e-09
 66 19      -1.6820700143546e-09    -6.8553405470023e-10
 66 20      -9.0020203397769e-10    -1.0236114026209e-09
 66 21      -2.2685489912862e-10    -1.2815406923971e-09
 66 22       3.1773846435106e-09     2.1064108381052e-09
 66 23       2.8215700835525e-09     2.6499407299850e-09
 66 24      -2.6746154149077e-10     1.2976019255709e-09
 66 25       8.2821828521885e-10     3.2532679031834e-10
 66 26       3.4726605053263e-09     1.0557912267694e-09
 66 27       3.0227540862496e-09    -6.2816894020893e-10
 66 28       9.6836959940066e-10    -1.7352224228438e-09
 66 29      -2.6135897856228e-09     2.4354550525043e-09
 66 30       2.5807606491838e-09    -2.8950586799253e-09
 66 31      -1.9087392852776e-09    -2.7774132165708e-10
 66 32      -4.9543802080561e-10     1.0718648389405e-09
 66 33       1.9193820481564e-10    -4.7274104784946e-09
 66 34       8.4150853818454e-10     1.5766635435896e-09
 66 35       1.4791430383847e-09     2.9049736040847e-10
 66 36      -2.2361582627852e-09    -2.1457546082695e-09
 66 37       2.7919723241870e-10     1.5995269618333e-09
 66 38       1.6777403882772e-09     3.3581892204600e-09
 66 39      -5.5247005677431e-10     4.5412085217460e-09
 66 40      -2.6590951604197e-09    -2.4654758416786e-09
 66 41      -1.9301285095502e-09     3.7265464486929e-09
 66 42      -3.7427216689745e-09    -2.7064675368083e-09
 66 43      -4.7517517498298e-10    -1.3992781324794e-09
 66 44       6.7977824696929e-10    -5.0546090279578e-09
 66 45       1.3253077133708e-09    -1.6411670257858e-09
 66 46      -2.6670835521540e-10    -2.9563281844623e-09
 66 47       3.3092055270823e-09    -1.5076390857446e-09
 66 48       4.8671073403848e-09    -2.0019886029843e-10
 66 49       2.0085771420065e-09     3.3215965613341e-09
 66 50      -1.3117001527307e-09     2.2391333076562e-09
 66 51      -1.9468360111139e-09    -1.4496216425567e-09
 66 52      -1.8657311369931e-09     3.0110876122217e-10
 66 53      -3.0576033671434e-09    -3.9512475965707e-09
 66 54      -1.9279462468630e-09    -1.9868989359279e-09
 66 55      -7.4152524304826e-10    -3.0791572013515e-09
 66 56      -6.7659156200066e-10     6.5273650149459e-10
 66 57       1.6827542982400e-09     4.1817086016935e-09
 66 58      -1.2176799371143e-09    -1.8843367297761e-09
 66 59       1.7048151263507e-09     3.5192558804721e-09
 66 60      -9.2528076884347e-10    -4.1688093472749e-09
 66 61       2.0098786949988e-09    -5.9696588244105e-10
 66 62       6.7581199411239e-09     6.7033409063370e-10
 66 63       1.4094822757051e-09     5.6005789882975e-09
 66 64       2.9068801093556e-10    -6.1455500860411e-10
 66 65      -3.6298204331027e-09     2.0700166254538e-09
 66 66      -3.4055964284490e-09    -2.4335487990766e-10
 67  1      -2.9515201574479e-09     3.2541985629814e-09
 67  2       1.2728841024378e-10    -3.1011994540073e-09
 67  3      -8.9339008398725e-10    -1.4118968229269e-10
 67  4      -2.5680487804088e-09     2.6024788190923e-09
 67  5       2.5496719779535e-10     1.9519773428146e-09
 67  6      -4.4964017999902e-10     4.2155937445638e-10
 67  7      -3.6457872799647e-09    -2.0807825149871e-09
 67  8       3.3057591444293e-09    -2.8826811644903e-09
 67  9       2.1511925712239e-09     2.4176345463923e-09
 67 10       1.7209696215059e-09     5.7795614047858e-10
 67 11       1.9947693089621e-09     1.0025095687915e-10
 67 12      -3.6534764288636e-09    -1.4534820994138e-09
 67 13       2.2311709913718e-09    -1.1654734511839e-09
 67 14       3.1948965897386e-09     1.8494658804501e-09
 67 15       1.4337143073380e-09    -2.1912307524445e-10
 67 16       6.2151438457842e-10     1.6310746461967e-09
 67 17      -3.4061048720184e-09    -4.6080504791418e-10
 67 18      -8.1848193257898e-10     3.3519457646624e-09
 67 19      -2.1378904230230e-10     1.3632485931001e-09
 67 20       2.9509692737229e-09    -2.1829814197590e-09
 67 21      -2.4099008344378e-09     5.1552844511434e-10
 67 22      -2.4987964512479e-09     5.7259750476646e-09
 67 23       2.6308108991705e-09    -1.9020294508133e-09
 67 24       1.7104668979959e-09    -2.0249653782576e-09
 67 25       2.8999652358407e-09     1.0624488565596e-09
 67 26       2.8605019057431e-09     1.2899301484486e-09
 67 27       1.5019621143248e-09     1.1620440293459e-09
 67 28      -1.6756563815012e-09    -1.8366594108932e-09
 67 29      -9.8157073713695e-10     1.2996217826848e-09
 67 30       9.2750778924150e-10    -1.7118552080846e-09
 67 31      -9.6495057794730e-10     3.1816549449121e-09
 67 32       4.7285319773490e-11    -1.6062863490087e-09
 67 33      -2.2613070745750e-09     7.5246285354332e-11
 67 34       7.0543357221837e-10     1.5945235014751e-09
 67 35      -2.5839782378586e-09    -1.5417345461169e-09
 67 36      -2.3650601402615e-09    -2.0491409270510e-09
 67 37      -2.9219081973217e-09    -9.1162836908096e-10
 67 38       2.6141759069920e-09     1.9429580978900e-10
 67 39      -5.3535393580101e-10     5.0776193470585e-12
 67 40      -3.7186214659984e-10     9.0917722524510e-11
 67 41      -3.2041014308411e-10    -2.8185643490919e-09
 67 42      -4.4524864310540e-10     2.0028464382610e-09
 67 43       2.2431657694105e-09    -2.9335216147831e-09
 67 44       6.2250429287146e-10     9.0991732090216e-11
 67 45      -1.4113084327569e-09     1.5946297578884e-09
 67 46      -3.0311814971041e-09     7.2250839550719e-10
 67 47      -2.1485098967441e-09    -2.1769072054180e-09
 67 48       3.0051018054959e-09    -2.9694391470488e-09
 67 49       1.3319174756579e-09     2.4258700536215e-09
 67 50       1.8220869147714e-09     1.1396647885754e-10
 67 51       4.9284878210908e-09    -1.8192574146563e-09
 67 52       4.4555551960581e-09     1.6480710445704e-09
 67 53       1.7471454424577e-11    -5.2805954082675e-10
 67 54       4.4599144432840e-10    -6.0523124598937e-10
 67 55       4.1156729194308e-10     7.9674600252557e-09
 67 56      -4.6138472870434e-09    -3.6025657296393e-09
 67 57       2.3517931691036e-09    -1.3955253635131e-09
 67 58      -2.4254864187588e-09    -1.1158422293428e-09
 67 59       4.7852814852472e-10    -3.1177730296002e-09
 67 60       3.4960284097810e-09    -4.6709739581285e-11
 67 61       2.1832252718229e-09    -2.4586442488854e-09
 67 62       3.3417310991740e-09    -6.0213611317940e-09
 67 63       2.1102411045013e-09     4.2698236474651e-09
 67 64       9.5612394893659e-10    -3.7785262760810e-09
 67 65      -2.4599648901289e-10     1.6286715184612e-09
 67 66       8.1676589433277e-11    -1.9368422653813e-09
 67 67      -4.3213494075850e-10     2.4931455341316e-09
 68  1      -4.8024762939220e-10     2.3823011468058e-09
 68  2      -1.5242859093641e-09    -7.4629362427616e-10
 68  3      -4.1214496763616e-09     1.5607646137617e-09
 68  4       1.8348625388510e-09     1.2951703661994e-09
 68  5      -5.8486952013174e-10    -4.7060895655376e-10
 68  6       9.7074878117454e-10     1.7049488979350e-09
 68  7       1.6892145242494e-09    -2.5089788964273e-09
 68  8      -2.8643940832920e-09    -4.5067611151808e-10
 68  9       6.0963971568495e-10     1.0859669712721e-10
 68 10      -1.2706892578218e-09     1.2435582279777e-09
 68 11       3.3955023550412e-09    -2.3108123512726e-09
 68 12       7.7703452344724e-10     8.3277462845564e-10
 68 13       4.0361748601801e-10    -1.6489454893841e-09
 68 14       6.4993315320376e-11     1.1950395523216e-10
 68 15       3.0657154178305e-09     6.1236317318399e-10
 68 16       6.5933986186731e-10    -2.9089600467546e-09
 68 17      -1.9531155359300e-09     2.6330456748161e-12
 68 18      -9.0059071625777e-10     1.9870179201434e-09
 68 19       4.7039342444145e-09     6.2851293938234e-10
 68 20       1.9824005927213e-09    -1.4487533633129e-10
 68 21      -2.1258721319172e-09     2.3472303728675e-09
 68 22      -2.7607717770705e-09    -1.8366560950426e-09
 68 23      -2.6669561282601e-09     2.7759907881791e-10
 68 24       1.6418123873833e-09    -3.3190050019899e-10
 68 25      -1.3437375617330e-09     2.1782711806954e-09
 68 26      -1.8755234513343e-09     9.4365848942690e-10
 68 27      -1.9223738739989e-09    -3.2967442558650e-10
 68 28       4.6389282196189e-10    -3.4907170983951e-10
 68 29       1.3766589377247e-09    -1.7560121454901e-09
 68 30       7.6868464918786e-10     8.5875778963923e-10
 68 31       6.3554981347677e-10    -4.7519834616903e-10
 68 32      -2.7584168360849e-09     2.2066343009884e-09
 68 33       2.1879705759866e-09    -4.8161749781899e-10
 68 34      -1.3539982923759e-09     2.2382838987095e-09
 68 35      -1.7442739746946e-09     1.9601235092000e-10
 68 36       3.6730241553868e-09     1.3149756590546e-09
 68 37      -4.5720891384657e-09     1.8819066871322e-09
 68 38      -1.4244073265137e-09    -3.4004479963534e-09
 68 39      -1.7824890084213e-09    -9.3409849738800e-11
 68 40       1.1510753733111e-09     5.0040546540069e-10
 68 41       4.0629961503618e-09    -5.5563286444217e-09
 68 42      -1.6278896838133e-09     2.3348577422876e-09
 68 43       1.4729453447904e-09    -1.2425419143335e-09
 68 44       1.1209841501226e-09     2.4107945524402e-09
 68 45       5.2699638314589e-10     1.3445000935313e-09
 68 46      -2.6918543704988e-09     3.7161413990986e-10
 68 47      -1.2465903552938e-09    -4.5402327109833e-10
 68 48      -1.3788358923488e-09    -4.5032326548690e-10
 68 49      -4.3335743711974e-11     2.2546669206741e-09
 68 50      -2.7811466044457e-09     6.9896861067982e-10
 68 51       3.3005369928992e-09    -1.0824669883496e-09
 68 52      -1.8811921637229e-09    -1.7990303870299e-10
 68 53      -2.3162650606208e-09     9.9966407673992e-10
 68 54      -2.1291021937750e-09    -8.1442778683597e-10
 68 55      -5.8260987773879e-11    -3.3818273584375e-09
 68 56       3.2893799451289e-09    -4.7361943189760e-09
 68 57       2.3561100113806e-09     2.2635541151657e-09
 68 58       1.3354380663319e-09     5.7338063399001e-10
 68 59       6.3386567331456e-09     4.9449935843362e-09
 68 60      -1.9925371739826e-09     2.2137064734733e-09
 68 61       1.0914268606327e-09     9.6851998162172e-11
 68 62       2.6970332863488e-09     2.4900401311982e-09
 68 63      -7.8661480245013e-10    -4.1373362344993e-09
 68 64      -3.0012561600033e-09    -4.3789674647826e-09
 68 65       2.8884739284336e-09    -6.6265463021356e-10
 68 66       1.3231636311532e-09    -8.4521364114152e-10
 68 67       3.6467272391874e-09    -7.6269672670777e-10
 68 68      -7.2058775266865e-10     4.3683836936488e-10
 69  1       1.4028656619296e-09    -2.9981771783777e-09
 69  2      -2.4007295173160e-09     1.8345779456321e-09
 69  3       2.2924835015979e-09    -2.5895840227855e-09
 69  4      -1.9349902788340e-09    -2.0153665410637e-10
 69  5       1.9811210774307e-09     2.7501263164774e-09
 69  6       7.6669037719114e-10     1.6143732458328e-09
 69  7       2.7913545825275e-09     4.5072757628378e-10
 69  8      -5.2771438427152e-10     1.9108740757918e-09
 69  9      -1.9987648042815e-09     1.0795255070830e-09
 69 10       1.5758426480316e-09    -6.4655463722342e-10
 69 11      -2.5825258088356e-09     2.4952625346834e-09
 69 12       9.0951061506906e-10     8.9719740424378e-10
 69 13      -1.5996418457024e-09    -5.3013035805702e-09
 69 14      -8.5661177283650e-11     1.6523006294542e-09
 69 15      -7.3534972182749e-10    -3.1606882894531e-09
 69 16      -3.5177651019690e-09    -3.6226404238230e-09
 69 17      -1.1746229015878e-10    -3.4083038731462e-09
 69 18      -7.0841389774380e-10    -5.7583284505486e-11
 69 19       2.6619570901726e-09     2.0346190222546e-09
 69 20       3.3995137903247e-09    -9.8778734865800e-10
 69 21      -2.3661377002271e-09     2.4336518796237e-09
 69 22      -2.2058737325778e-09    -1.2525555839870e-09
 69 23      -1.6626892452241e-10     1.3244384143527e-09
 69 24       2.3462560430979e-09     2.0087852587815e-09
 69 25      -2.1960599290517e-09    -1.3310225068731e-09
 69 26      -4.8729748581736e-09     3.2006904267025e-09
 69 27      -3.4545826065510e-09    -2.7539571490257e-10
 69 28      -8.2221487640609e-10    -2.2918420227834e-10
 69 29      -9.1792662122673e-10    -1.8935285037569e-09
 69 30      -8.9862159637048e-10     5.7721454068255e-10
 69 31      -1.0977085250708e-09    -1.3924833722019e-09
 69 32       1.0223058916373e-09    -4.3695229476823e-10
 69 33       3.5142139452267e-09     6.4317109336610e-10
 69 34      -1.6196112436350e-09     1.5836201572280e-09
 69 35      -9.2129085547020e-10     2.0047999896280e-09
 69 36       3.5045447316583e-09     1.6443358919979e-09
 69 37      -1.6905021909452e-09     4.9894170771862e-09
 69 38      -3.2689755081963e-09    -1.1593894619720e-09
 69 39      -4.3199959569807e-10    -1.0150994197487e-09
 69 40      -8.4551259885440e-10    -2.7253196861038e-09
 69 41      -1.6737287589080e-09    -9.7462744304892e-10
 69 42      -1.9507481003863e-09     1.4965907912821e-09
 69 43      -3.6702043187552e-10     1.1890701407373e-09
 69 44       1.6495787123122e-09    -2.3820965661061e-09
 69 45       2.0888988005469e-09     1.0383143830696e-09
 69 46       2.3498419313987e-10    -1.7238468701225e-09
 69 47       1.0993702895664e-09     2.4397038255170e-09
 69 48       1.0342137215142e-10     2.7168973479326e-10
 69 49       2.6748574427912e-09     1.0243208230102e-09
 69 50       2.1550548296680e-10    -4.1413295553720e-10
 69 51       3.2994847844987e-10    -9.5012142934549e-10
 69 52      -2.4663723997704e-09     6.2442595601433e-10
 69 53      -3.0674806420092e-09    -4.3278121821091e-09
 69 54       2.9527312055742e-09    -3.4371465206812e-09
 69 55       2.2177557332854e-09    -2.9421330558252e-09
 69 56      -1.8028054722016e-10    -1.9253853540388e-09
 69 57       1.3521867789869e-09    -6.8820558917580e-11
 69 58      -3.4579208423822e-09     2.1990549341570e-09
 69 59      -1.2082771650397e-09    -5.4462155259574e-09
 69 60       5.9857662926438e-10    -1.1602007529896e-09
 69 61       2.9841614997383e-09    -4.3418987590910e-09
 69 62      -4.1507417470937e-10    -2.0281598056819e-10
 69 63       2.8776947033365e-09     2.4579799937804e-09
 69 64      -2.9523828226091e-09     4.1231251723525e-09
 69 65       1.7367891364023e-09    -6.9843766838202e-10
 69 66      -9.7997784931996e-09     7.9563882603126e-10
 69 67       3.7448540400250e-10     1.3694911181849e-09
 69 68       3.2066999778913e-10     1.9564339645426e-09
 69 69       1.5040452454278e-09    -2.9755306756557e-09
 70  1      -4.4494855182313e-10    -2.3982663438087e-09
 70  2       1.3452567408798e-09     1.5561810985966e-09
 70  3       1.2346606403549e-09     3.6401273519328e-10
 70  4       1.3836778801709e-09     1.1540295864037e-09
 70  5       6.5004317853860e-10     2.3135138061634e-09
 70  6      -1.6648129766414e-09    -9.1026723091938e-11
 70  7       5.3768292089666e-10     5.7783046389817e-10
 70  8       2.9739548217738e-09    -1.1676472618667e-09
 70  9      -3.3777800800103e-10    -3.9869764726969e-10
 70 10      -8.0732614510974e-10    -7.3127874706998e-10
 70 11      -1.5377004574196e-09     3.0967548953599e-09
 70 12      -1.8259972700581e-10     1.1252007004838e-09
 70 13       1.2058232945649e-09    -4.3770999397028e-10
 70 14       2.1339429269404e-09    -1.0122330451180e-09
 70 15      -1.5330793070341e-09     1.7710038572406e-09
 70 16      -1.9188299523961e-09    -9.8981927872103e-10
 70 17       5.6702836501185e-10     5.7310817768208e-10
 70 18      -3.2683756421720e-09    -5.9023576120579e-10
 70 19      -1.7326697795227e-10    -1.3843156203121e-09
 70 20      -3.4097879258405e-09    -2.9080512101065e-11
 70 21       8.3739533383878e-10    -1.3235400289175e-09
 70 22       8.3741013494561e-11    -1.7538097846130e-09
 70 23       2.3986626097649e-09    -6.2126390619893e-10
 70 24      -1.2045811011052e-09     2.3370275784559e-09
 70 25      -1.1020941857382e-12    -1.8585790701015e-09
 70 26      -1.8068828184524e-09     1.5358291526957e-09
 70 27      -1.1369867766670e-09    -7.3414967384077e-10
 70 28      -1.7021677679425e-09     1.3163650064374e-09
 70 29       6.8491592012631e-10     1.6757983543182e-09
 70 30       6.5320385106439e-10     7.3728053891331e-10
 70 31      -1.4241916687781e-09    -1.2354875250745e-09
 70 32      -1.0686789956476e-09    -8.6677634273790e-13
 70 33      -7.2301261935984e-10     4.2339053069861e-10
 70 34       9.4567042619420e-10     7.8356681296772e-10
 70 35      -4.6235289843035e-09    -3.0244815755638e-09
 70 36       1.7251831022061e-09    -1.0024965030930e-09
 70 37      -2.7626582367925e-09     2.1312322061621e-09
 70 38      -1.1681357250551e-09    -2.7459358311689e-09
 70 39       3.6511933429986e-09    -2.5811746431866e-09
 70 40      -1.3016053259604e-09     5.7812016180786e-10
 70 41       2.7170129782920e-09     1.6836978706553e-09
 70 42      -4.6241122932797e-10     5.2103639078180e-11
 70 43      -1.9559979899626e-09    -4.2790153234441e-10
 70 44       1.8142406373852e-09     9.5528319163903e-10
 70 45      -7.7709413550040e-10     3.0346547203254e-09
 70 46      -9.2800803371964e-10     5.2619067402336e-10
 70 47      -5.3371477191181e-10    -1.1802233330302e-09
 70 48       3.6861120347853e-10    -2.8043830519529e-09
 70 49      -4.1429971840422e-11    -1.4836671123063e-09
 70 50       5.5209149112911e-09    -1.7707218207412e-10
 70 51       9.1608011753439e-10     2.4474337772688e-09
 70 52      -5.4979984104551e-10     3.5876357422747e-09
 70 53      -3.0686435072611e-09    -1.3216511944058e-10
 70 54       2.5576736692916e-09     2.7375331299366e-09
 70 55      -1.7941976701653e-09     8.6295297493360e-10
 70 56       3.2474105225112e-09     1.7149161701680e-09
 70 57       6.7612684535310e-10    -5.2769905139032e-10
 70 58      -4.0275857439885e-09    -2.9359639008044e-09
 70 59       6.2254357738755e-09    -3.3315952554667e-09
 70 60      -8.1244270819635e-10     3.6011896232434e-09
 70 61       9.9390300513072e-10    -2.6390268484379e-09
 70 62       1.6649845848712e-09     1.6843599969839e-09
 70 63      -2.8924350037716e-09     1.2961801959167e-09
 70 64      -4.2787640917898e-10     5.3487096573243e-10
 70 65       2.0684620952280e-09     2.2276880042178e-09
 70 66      -1.2647204125907e-09     3.5642331234869e-09
 70 67       3.2648250022545e-10    -1.5879846172579e-10
 70 68      -3.5719156189281e-09     7.6293711770389e-10
 70 69      -7.3172085446634e-10     1.8159898121212e-09
 70 70      -6.4306933369990e-10    -1.8619596177139e-10
END Coefficients
`;

// worker/physics/grv-file.ts
var INTEGER = /^[+-]?\d+$/;
var DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
function parseInteger(text, what, source) {
  if (text === void 0 || !INTEGER.test(text)) throw new Error(`${source}: ${what} "${text ?? ""}" is not an integer`);
  return Number(text);
}
function parseDecimal(text, what, source) {
  if (text === void 0 || !DECIMAL.test(text)) throw new Error(`${source}: ${what} "${text ?? ""}" is not a number`);
  return Number(text);
}
function splitHeader(line) {
  const parts = line.split(/\s/);
  while (parts.length > 1 && parts[parts.length - 1] === "") parts.pop();
  return parts;
}
function parseGrv(text, source = "gravity file") {
  const lines = text.split(/\r\n|\r|\n/);
  let i = 0;
  let degree;
  let order = 0;
  let gm = 0;
  let refDistance = 0;
  let normalized = false;
  for (; ; i++) {
    const line = lines[i];
    if (line === void 0) throw new Error(`${source}: no "BEGIN Coefficients" line`);
    const parts = splitHeader(line);
    const key = parts[0];
    const value = parts[parts.length - 1];
    if (key === "Degree") degree = parseInteger(value, "Degree", source);
    else if (key === "Order") order = parseInteger(value, "Order", source);
    else if (key === "Gm") gm = parseDecimal(value, "Gm", source);
    else if (key === "RefDistance") refDistance = parseDecimal(value, "RefDistance", source);
    else if (key === "Normalized") normalized = value === "Yes";
    else if (key === "BEGIN") break;
  }
  if (degree === void 0) throw new Error(`${source}: size (Degree) of the gravity field not found`);
  const coefficients = [];
  for (i++; ; i++) {
    const line = lines[i];
    if (line === void 0) throw new Error(`${source}: no "END Coefficients" line`);
    const tokens = line.split(" ").filter((t) => t !== "");
    const first = tokens.length > 0 ? tokens[0] : line.trim();
    if (first === "END") break;
    if (tokens.length !== 4) continue;
    const n = parseInteger(tokens[0], "degree index", source);
    const m = parseInteger(tokens[1], "order index", source);
    if (n > degree || m > degree) throw new Error(`${source}: coefficient (${n}, ${m}) exceeds Degree ${degree}`);
    coefficients.push({
      n,
      m,
      c: parseDecimal(tokens[2], `C(${n},${m})`, source),
      s: parseDecimal(tokens[3], `S(${n},${m})`, source)
    });
  }
  return { degree, order, gm, refDistance, normalized, coefficients };
}

// worker/physics/jat-gravity.ts
var FACTORIALS = (() => {
  const f = [1, 1];
  for (let n = 2; n <= 170; n++) f.push(n * f[n - 1]);
  return f;
})();
function factorial(n) {
  return n < FACTORIALS.length ? FACTORIALS[n] : Infinity;
}
function jatNormFactor(n, m) {
  const nmFact = factorial(n - m);
  const npmFact = factorial(n + m);
  const delta = m === 0 ? 1 : 0;
  const num = nmFact * (2 * n + 1) * (2 - delta);
  return Math.sqrt(num / npmFact);
}
var JAT_GRV_OFFSET = 1;
function setIfInside(table, i, j, value) {
  const row = table[i];
  if (row !== void 0 && j < row.length) row[j] = value;
}
function checkJatGravitySize(nDesired, mDesired, grv) {
  const sizes = `degree ${nDesired}, order ${mDesired}`;
  if (nDesired > grv.degree || mDesired > grv.order) {
    throw new Error(`desired size (${sizes}) is greater than the gravity file's maximum (${grv.degree}\xD7${grv.order})`);
  }
  if (!Number.isInteger(nDesired) || !Number.isInteger(mDesired) || mDesired < 0 || mDesired > nDesired) {
    throw new Error(`unusable gravity size (${sizes}): need 0 \u2264 order \u2264 degree`);
  }
  if (nDesired >= grv.degree || nDesired >= grv.order) {
    throw new Error(`gravity size (${sizes}) needs coefficients that JAT drops: it keeps degrees below ${Math.min(grv.degree, grv.order)}`);
  }
}
var JatGravityModel = class {
  constructor(n_desired, m_desired, grv, jatOffset = true) {
    this.n_desired = n_desired;
    this.m_desired = m_desired;
    const offset = jatOffset ? JAT_GRV_OFFSET : 0;
    this.GM = grv.gm + offset;
    this.R_ref = grv.refDistance + offset;
    checkJatGravitySize(n_desired, m_desired, grv);
    this.CS = Array.from({ length: grv.degree }, () => new Array(grv.order).fill(0));
    this.CS[0][0] = 1;
    for (const k of grv.coefficients) {
      const f = grv.normalized ? jatNormFactor(k.n, k.m) : 1;
      setIfInside(this.CS, k.n, k.m, f * k.c);
      if (k.m > 0) setIfInside(this.CS, k.m - 1, k.n, f * k.s);
    }
    const dim = n_desired + 2;
    this.V = Array.from({ length: dim }, () => new Array(dim).fill(0));
    this.W = Array.from({ length: dim }, () => new Array(dim).fill(0));
  }
  n_desired;
  m_desired;
  GM;
  R_ref;
  CS;
  /** Recursion tables, (n_desired + 2)², left with the last evaluation (traced by OSK). */
  V;
  W;
  rBodyFixed = [0, 0, 0];
  /** Fills V and W for the Earth-fixed position E·r (M&G eq. 3.29–3.31). */
  computeVW(r, e) {
    const rb = this.rBodyFixed;
    for (let i = 0; i < 3; i++) {
      const ei = e[i];
      let s = 0;
      for (let k = 0; k < 3; k++) s += ei[k] * r[k];
      rb[i] = s;
    }
    const rSqr = 0 + rb[0] * rb[0] + rb[1] * rb[1] + rb[2] * rb[2];
    const rRef = this.R_ref;
    const rho = rRef * rRef / rSqr;
    const x0 = rRef * rb[0] / rSqr;
    const y0 = rRef * rb[1] / rSqr;
    const z0 = rRef * rb[2] / rSqr;
    const V = this.V;
    const W = this.W;
    const nMax = this.n_desired;
    let v = rRef / Math.sqrt(rSqr);
    V[0][0] = v;
    W[0][0] = 0;
    v = z0 * v;
    V[1][0] = v;
    W[1][0] = 0;
    for (let n = 2; n <= nMax + 1; n++) {
      v = ((2 * n - 1) * z0 * V[n - 1][0] - (n - 1) * rho * V[n - 2][0]) / n;
      V[n][0] = v;
      W[n][0] = 0;
    }
    for (let m = 1; m <= this.m_desired + 1; m++) {
      const vPrev = V[m - 1][m - 1];
      const wPrev = W[m - 1][m - 1];
      V[m][m] = (2 * m - 1) * (x0 * vPrev - y0 * wPrev);
      W[m][m] = (2 * m - 1) * (x0 * wPrev + y0 * vPrev);
      if (m <= nMax) {
        V[m + 1][m] = (2 * m + 1) * z0 * V[m][m];
        W[m + 1][m] = (2 * m + 1) * z0 * W[m][m];
      }
      for (let n = m + 2; n <= nMax + 1; n++) {
        V[n][m] = ((2 * n - 1) * z0 * V[n - 1][m] - (n + m - 1) * rho * V[n - 2][m]) / (n - m);
        W[n][m] = ((2 * n - 1) * z0 * W[n - 1][m] - (n + m - 1) * rho * W[n - 2][m]) / (n - m);
      }
    }
  }
  /** Acceleration [m/s²] in ECI at ECI position r, with e the ECI→ECEF matrix; into `out`. */
  gravity(r, e, out) {
    this.computeVW(r, e);
    const V = this.V;
    const W = this.W;
    const CS = this.CS;
    let ax = 0;
    let ay = 0;
    let az = 0;
    for (let m = 0; m <= this.m_desired; m++) {
      for (let n = m; n <= this.n_desired; n++) {
        const vn = V[n + 1];
        const wn = W[n + 1];
        if (m === 0) {
          const c = CS[n][0];
          ax = ax - c * vn[1];
          ay = ay - c * wn[1];
          az = az - (n + 1) * c * vn[0];
        } else {
          const c = CS[n][m];
          const s = CS[m - 1][n];
          const fac = 0.5 * (n - m + 1) * (n - m + 2);
          ax = ax + (0.5 * (-c * vn[m + 1] - s * wn[m + 1]) + fac * (c * vn[m - 1] + s * wn[m - 1]));
          ay = ay + (0.5 * (-c * wn[m + 1] + s * vn[m + 1]) + fac * (-c * wn[m - 1] + s * vn[m - 1]));
          az = az + (n - m + 1) * (-c * vn[m] - s * wn[m]);
        }
      }
    }
    const scale = this.GM / (this.R_ref * this.R_ref);
    ax = ax * scale;
    ay = ay * scale;
    az = az * scale;
    for (let i = 0; i < 3; i++) out[i] = 0 + e[0][i] * ax + e[1][i] * ay + e[2][i] * az;
    return out;
  }
};

// worker/models/environment/osk-gravity-model.ts
var UNIX_EPOCH_MJD = 40587;
var EARTH_ROTATION_RATE = 1.002737909350795 * 2 * Math.PI / 86400;
var ORIENTATION_REUSE_S = 60;
var jgm3;
function jgm3Field() {
  return jgm3 ??= parseGrv(JGM3_GRV, "JGM3.grv");
}
var OSKGravityModel = class extends defineModel({
  className: "org.opensimkit.models.environment.OSKGravityModel",
  type: "OSKGravity1",
  solver: { name: "none", maxStep: 10, minStep: 1e-3 },
  lists: ["timeStep"],
  summary: "JGM-3 spherical-harmonics gravity (JAT) at the structure position",
  ports: {},
  variables: {
    order: manipulatable.int("Order of the spherical-harmonics expansion"),
    degree: manipulatable.int("Degree of the spherical-harmonics expansion"),
    scPositionECI: manipulatable.array(3, "m", "Spacecraft position in ECI, from the structure"),
    // Read under `quirks.gravityClockFromWallClock` only: JAT's Time() took the wall-clock date at
    // load (with the day of the week as the day of the month) as this origin; the reference tables
    // need 56114.54898148148. `corrected` always orients the Earth for the simulated date.
    timeOriginMJD: manipulatable.double("d", "MJD (UTC) of mission time 0 (osk-3.7 physics only); the default (the Unix epoch) orients the Earth for the simulated date", {
      initial: UNIX_EPOCH_MJD
    }),
    gravAcceleration: readable.array(4, "m/s^2", "Gravity [|g|, unit vector x, y, z] in ECI")
  }
}) {
  /** JAT objects, named as the Java fields in the traces. */
  convertedMissionTime = new JatTime(UNIX_EPOCH_MJD);
  earthReference = new JatEarthRef(this.convertedMissionTime);
  gravityModel = null;
  eci2ECEFMatrix = zeroMat3();
  /** The last acceleration, as a unit vector after timeStep (JAT's array, divided in place). */
  gravityVector = [0, 0, 0];
  scPositionVector = [0, 0, 0];
  /** The Earth orientation of the structure's link (gravityAccelerationEci), cached by time. */
  linkTime = new JatTime(UNIX_EPOCH_MJD);
  linkEarth = new JatEarthRef(this.linkTime);
  linkCachedAt = NaN;
  linkCached = zeroMat3();
  linkTurned = zeroMat3();
  init() {
    const q = this.ctx.quirks;
    const origin = q.gravityClockFromWallClock ? this.timeOriginMJD : UNIX_EPOCH_MJD;
    this.convertedMissionTime = new JatTime(origin, q.leapSecondTable1999);
    this.earthReference = new JatEarthRef(this.convertedMissionTime);
    this.linkTime = new JatTime(origin, q.leapSecondTable1999);
    this.linkEarth = new JatEarthRef(this.linkTime);
    this.linkCachedAt = NaN;
    const [n, m] = q.gravityOrderAsDegree ? [this.order, this.degree] : [this.degree, this.order];
    try {
      this.gravityModel = new JatGravityModel(n, m, jgm3Field(), q.grvFileAddsOne);
    } catch (e) {
      throw new Error(`Model '${this.name}': JGM3.grv, ${e.message}`);
    }
    this.gravAcceleration.fill(0, 0, 4);
  }
  timeStep() {
    const p = this.scPositionECI;
    if (p[0] === 0 && p[1] === 0 && p[2] === 0) return STEP_OK;
    const model = this.gravityModel;
    if (!model) throw new Error(`Model '${this.name}': timeStep before init`);
    for (let i = 0; i < 3; i++) this.scPositionVector[i] = p[i];
    const t = this.ctx.time.getSimulatedMissionTimeAsDouble();
    let a;
    if (this.ctx.quirks.gravityClockFromWallClock) {
      this.convertedMissionTime.update(t);
      this.eci2ECEFMatrix = this.earthReference.eci2ecef(this.convertedMissionTime);
      a = model.gravity(this.scPositionVector, this.eci2ECEFMatrix, this.gravityVector);
    } else {
      a = this.gravityAccelerationEci(this.scPositionVector, t, this.gravityVector);
    }
    const mag = Math.sqrt(0 + a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (let i = 0; i < 3; i++) a[i] = a[i] / mag;
    const g = this.gravAcceleration;
    g[0] = mag;
    g[1] = a[0];
    g[2] = a[1];
    g[3] = a[2];
    return STEP_OK;
  }
  gravityAccelerationEci(r, missionTimeS, out) {
    const model = this.gravityModel;
    if (!model) throw new Error(`Model '${this.name}': gravity requested before init`);
    if (!(Math.abs(missionTimeS - this.linkCachedAt) <= ORIENTATION_REUSE_S)) {
      this.linkTime.update(missionTimeS);
      this.linkCached = this.linkEarth.eci2ecef(this.linkTime);
      this.linkCachedAt = missionTimeS;
    }
    return model.gravity(r, turnedAboutZ(this.linkCached, EARTH_ROTATION_RATE * (missionTimeS - this.linkCachedAt), this.linkTurned), out);
  }
};
function turnedAboutZ(m, angle, out) {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  for (let j = 0; j < 3; j++) {
    const x = m[0][j];
    const y = m[1][j];
    out[0][j] = c * x + s * y;
    out[1][j] = -s * x + c * y;
    out[2][j] = m[2][j];
  }
  return out;
}

// worker/models/sensors/temperature-sensor.ts
var TemperatureSensor = class extends defineModel({
  className: "org.opensimkit.models.TemperatureSensor",
  // the name input files use
  solver: { name: "none", maxStep: 10, minStep: 1e-3 },
  lists: ["timeStep"],
  // kernel lists it joins besides the meshes
  summary: "Passes gas through and measures its temperature.",
  ports: GAS_LINE_PORTS,
  // inputPort and outputPort, both PureGasPort
  variables: {
    temperature: readable.double("K", "Temperature of the gas passing through")
  }
}) {
  /** The downstream demand goes upstream unchanged: the sensor takes no gas. */
  backIterStep() {
    const out = this.outputPort;
    if (rejectsBoundaryDemand(out, "port 1", this.name, this.ctx.log)) return STEP_ERROR;
    this.inputPort.setBoundary(out.boundaryFluid, out.boundaryPressure, out.boundaryTemperature, out.boundaryMassflow);
    return STEP_OK;
  }
  iterationStep() {
    const inp = this.inputPort;
    this.temperature = inp.temperature;
    this.outputPort.setOutput(inp.fluid, inp.pressure, inp.temperature, inp.massflow);
    return STEP_OK;
  }
};

// worker/models/index.ts
var standardLibrary = new Map(
  [HPBottleT1, PipeT1, JunctionT1, FilterT1, PRegT1, SplitT1, TankT1, FluidFlowValve, EngineController, IntervalController, Engine, ScStructure, OSKGravityModel, TemperatureSensor].map(
    (cls) => [cls.descriptor.className, cls]
  )
);

// worker/kernel/profile.ts
var OSK37_QUIRKS = Object.freeze({
  fixedAccuracy: true,
  firstRowAtUnixEpoch: true,
  logOutputWindowIgnored: true,
  firstStepFromUnsetState: true,
  normIgnoresNegative: true,
  tankIntegratorFourCalls: true,
  truncatedPi: true,
  nusseltIntegerExponent: true,
  laminarNoHeatTransfer: true,
  splitNaNAtZeroDemand: true,
  tankFirstWallRateFromZero: true,
  tankBlowdownNeverEnabled: true,
  tankDeliversWhenEmpty: true,
  regulatorAboveInletPressure: true,
  valveFixedReferenceFlow: true,
  clockHalfSecondPerStep: true,
  controllerRamp500s: true,
  engineOffPlaceholderThrust: true,
  engineNewtonSpuriousTerm: true,
  engineFitsUnbounded: true,
  atmosphereStratosphere2256: true,
  structureSemiImplicitEuler: true,
  structureMassConstant: true,
  thrustAlongDisplacement: true,
  ecefFromStartOfStepTime: true,
  ecefByMeanSiderealTime: true,
  ttMinusTaiTypo: true,
  truncatedEccentricity: true,
  gravityClockFromWallClock: true,
  grvFileAddsOne: true,
  leapSecondTable1999: true,
  gravityOrderAsDegree: true
});
var QUIRK_NAMES = Object.freeze(Object.keys(OSK37_QUIRKS));
var CORRECTED_QUIRKS = Object.freeze(
  Object.fromEntries(QUIRK_NAMES.map((q) => [q, false]))
);
var OSK37_PROFILE = Object.freeze({ name: "osk-3.7", library: standardLibrary, quirks: OSK37_QUIRKS });
var CORRECTED_PROFILE = Object.freeze({ name: "corrected", library: standardLibrary, quirks: CORRECTED_QUIRKS });
var PHYSICS_NAMES = ["osk-3.7", "corrected"];
function profileByName(name) {
  if (name === "osk-3.7") return OSK37_PROFILE;
  if (name === "corrected") return CORRECTED_PROFILE;
  throw new Error(`unknown physics profile "${name}" (known: ${PHYSICS_NAMES.join(", ")})`);
}

// worker/kernel/simulation.ts
var PROGRAM_NAME = "osk-web 0.1.0 (OpenSimKit 3.7 compatible)";
function loadSimulation(xmlText, file2, options = {}) {
  const sim2 = new Simulation(readOskXml(xmlText, file2), options);
  sim2.inputText = xmlText;
  return sim2;
}
var Simulation = class {
  file;
  log;
  columns;
  system;
  profile;
  missionStartMs;
  /** The input file's text, as loaded (a snapshot records its hash). */
  inputText = "";
  _state = "NOT_RUNNING";
  _steps = 0;
  /** OSK's `time`: start-of-step epoch seconds, accumulated by += dt as the Java loop does. */
  simTime = 0;
  table;
  frameListeners = [];
  tableListeners = [];
  boundaryListeners = [];
  finiteChecks;
  logged;
  layout;
  /**
   * Values of the last finite state, written as the end row when a state turns non-finite
   * (only the logged prefix is read back; subscriptions make the frames longer).
   */
  frameValues;
  lastFiniteValues;
  frozen = false;
  /** The starting state was already non-finite: the table holds no row at all. */
  noFiniteState = false;
  constructor(config, options = {}) {
    this.file = config.file;
    this.log = options.log ?? new SimLog();
    this.profile = options.profile ?? CORRECTED_PROFILE;
    this.system = buildSystem(config, { sets: options.sets ?? [], lenient: options.lenient ?? false, log: this.log, profile: this.profile });
    this.missionStartMs = this.system.time.getSimulatedMissionTime();
    this.logged = this.system.columns;
    this.layout = new TelemetryLayout(
      this.system.instances,
      this.logged.map((c) => ({ column: c.spec.unit === void 0 ? { header: c.header, model: c.model, variable: c.variable } : { header: c.header, model: c.model, variable: c.variable, unit: c.spec.unit }, target: c.target }))
    );
    this.columns = this.layout.columns;
    this.frameValues = new Float64Array(this.logged.length);
    this.lastFiniteValues = new Float64Array(this.logged.length);
    this.finiteChecks = collectFiniteChecks(this.system.models);
    const lo = config.logOutput;
    const k = this.system.kernel;
    const tableColumns = this.logged.map((c, i) => ({
      header: c.header,
      format: c.format,
      javaType: c.spec.type,
      read: () => this.frozen && isNumeric(c) ? fromFrame(c, this.lastFiniteValues[i]) : c.target[c.variable]
    }));
    this.table = new TableWriter(
      {
        delimiter: lo?.delimiter ?? "\\t",
        alignHeader: lo?.alignHeader ?? false,
        factor: lo?.factor ?? 1,
        systemDescription: k.systemDescription,
        caseDescription: k.caseDescription,
        noteDescription: k.noteDescription,
        programName: `${options.programName ?? PROGRAM_NAME}, physics ${this.profile.name}`,
        newline: options.newline ?? "\n",
        now: options.now ?? Date.now,
        write: (chunk) => {
          for (const l of this.tableListeners) l(chunk);
        },
        ...lo && !this.profile.quirks.logOutputWindowIgnored ? { inWindow: () => this.inLogWindow(lo.start, lo.end) } : {}
      },
      tableColumns
    );
  }
  get time() {
    return this.system.time;
  }
  get physics() {
    return this.profile.name;
  }
  get instances() {
    return this.system.instances;
  }
  get state() {
    return this._state;
  }
  get steps() {
    return this._steps;
  }
  get telemetryColumns() {
    return this.layout.columns;
  }
  onFrame(listener) {
    return addListener(this.frameListeners, listener);
  }
  onTable(listener) {
    return addListener(this.tableListeners, listener);
  }
  onLayout(listener) {
    return this.layout.onLayout(listener);
  }
  subscribe(instance, variable) {
    return this.layout.subscribe(instance, variable);
  }
  /**
   * Called at every step boundary, before the step's work (time-tagged scripts fire here); a
   * listener that pauses or finishes the run makes step() return without stepping.
   */
  onBoundary(listener) {
    return addListener(this.boundaryListeners, listener);
  }
  position() {
    return { state: this._state, steps: this._steps, simTime: this.simTime, table: this.table.position() };
  }
  /**
   * Continues at a snapshot's position once snapshot.ts has restored the models, ports and clock:
   * held (PAUSED) at that step, or NOT_RUNNING for a snapshot taken before the run began.
   */
  resumeAt(p) {
    const started = p.state !== "NOT_RUNNING";
    this.table.resume(p.table, started && this._state === "NOT_RUNNING");
    this._steps = p.steps;
    this.simTime = p.simTime;
    this._state = started ? "PAUSED" : "NOT_RUNNING";
    if (started) this.emitFrame();
  }
  read(instance, variable) {
    const inst = this.instances.get(instance);
    if (!inst) throw new Error(`The instance "${instance}" is unknown!`);
    if (!Object.hasOwn(inst.variables, variable)) throw new Error(`The field "${variable}" does not exist in class "${inst.className}"!`);
    return inst.target[variable];
  }
  start() {
    if (this._state !== "NOT_RUNNING") throw new Error(`cannot start: the simulation is ${this._state}`);
    this._state = "RUNNING";
    this.simTime = this.system.time.getSimulatedMissionTimeAsDouble();
    this.log.info("Starting simulation...", "SimKernel");
    this.table.writeHeader();
    for (const m of this.system.models) m.start();
    if (!this.profile.quirks.firstStepFromUnsetState) this.system.providerSubscriber.calc();
    this.log.info("Initial system boundary condition iteration...", "SimKernel");
    let converged = false;
    try {
      converged = this.iterateMeshes();
    } catch (e) {
      this.failOnDefect(e, void 0, "the initial iteration");
    }
    const bad = this.findNonFinite();
    if (bad) {
      this.noFiniteState = true;
      const value = this.valueOf(bad.model, bad.what);
      this.fail(`Model '${bad.model}': variable ${bad.what} is ${value} in the starting state (after init and the initial iteration); run stopped, the table holds no rows.`, bad.model, bad.what);
    }
    if (converged) this.table.writeFirstRow();
    this.emitFrame();
  }
  step() {
    if (this._state !== "RUNNING") throw new Error(`cannot step: the simulation is ${this._state}`);
    for (const l of this.boundaryListeners) {
      l();
      if (this._state !== "RUNNING") return;
    }
    const time = this.simTime;
    const dt = this.system.time.stepSize / 1e3;
    let current;
    try {
      for (const m of this.system.timeStepModels) {
        current = m;
        if (m.timeStep(time, dt) !== 0) this.fail(`Model '${m.name}' - timestep error! time: ${time}`, m.name);
      }
      current = void 0;
      this.system.providerSubscriber.calc();
      for (const m of this.system.regulStepModels) {
        current = m;
        if (m.regulStep() !== 0) this.fail(`Model '${m.name}' - regulation step error!`, m.name);
      }
      current = void 0;
      if (!this.iterateMeshes()) this.fail("Mesh iteration failed.");
    } catch (e) {
      this.failOnDefect(e, current, `step ${this._steps + 1}`);
    }
    this.system.time.update();
    this._steps++;
    this.checkFinite();
    this.table.afterStep();
    this.simTime = time + dt;
    this.emitFrame();
  }
  pause() {
    if (this._state === "RUNNING") this._state = "PAUSED";
  }
  resume() {
    if (this._state === "PAUSED") this._state = "RUNNING";
  }
  finish() {
    if (this._state === "FINISHED") return;
    if (this._state === "NOT_RUNNING") this.table.writeHeader();
    else if (!this.frozen && !this.noFiniteState) {
      const bad = this.findNonFinite();
      if (bad) {
        this.frozen = true;
        this.log.warn(`Model '${bad.model}': variable ${bad.what} is ${this.valueOf(bad.model, bad.what)} at the end; the last row holds the last finite state (step ${this._steps}).`, bad.model);
      }
    }
    this.table.writeEnd(!this.noFiniteState);
    this._state = "FINISHED";
    this.log.info("Computation finished.", "SimKernel");
  }
  /** Mesh passes of the last iteration, per top mesh (diagnostics). */
  meshPasses() {
    return this.system.topMeshes.map((m) => m.lastPasses);
  }
  /** logOutput's start/end [s], counted from the mission start time (manual §8.7). */
  inLogWindow(start, end) {
    const elapsed = (this.system.time.getSimulatedMissionTime() - this.missionStartMs) / 1e3;
    return elapsed >= start && elapsed <= end;
  }
  iterateMeshes() {
    for (const mesh of this.system.topMeshes) if (mesh.iterationStep() === 1) return false;
    return true;
  }
  /** A model threw (a defect, not an OSK error code): the run ends as for a failed step. */
  failOnDefect(e, current, where) {
    if (e instanceof OskRunError) throw e;
    const name = (current ?? activeModel(this.system.topMeshes))?.name;
    this.fail(`Model '${name ?? "?"}' failed in ${where}: ${e instanceof Error ? e.message : String(e)}`, name);
  }
  /** Ends the run; the host reports the error (it is not logged here, to be said once). */
  fail(message, model, variable) {
    this.finish();
    throw new OskRunError(message, model, variable);
  }
  checkFinite() {
    const bad = this.findNonFinite();
    if (bad) this.failNonFinite(bad.model, bad.what);
  }
  /** The first non-finite double of a model, or of a logged column (a port, the kernel). */
  findNonFinite() {
    for (const c of this.finiteChecks) {
      const what = c.probe(c.model);
      if (what !== null) return { model: c.model.name, what };
    }
    for (const c of this.logged) {
      if (c.spec.type === "double" && !Number.isFinite(c.target[c.variable])) return { model: c.model, what: c.variable };
    }
    return null;
  }
  valueOf(model, what) {
    const m = /^([\w$]+)(?:\[(\d+)\])?$/.exec(what);
    const raw = this.instances.get(model).target[m[1]];
    return m[2] === void 0 ? raw : raw[Number(m[2])];
  }
  failNonFinite(model, what) {
    const value = this.valueOf(model, what);
    this.frozen = true;
    this.fail(`Model '${model}': variable ${what} became ${value} in step ${this._steps}; run stopped, the table ends with the last finite state (step ${this._steps - 1}).`, model, what);
  }
  emitFrame() {
    const width = this.layout.columns.length;
    if (this.frameValues.length !== width) this.frameValues = new Float64Array(width);
    const values = this.frameValues;
    this.layout.read(values);
    const timeMs = this.system.time.simulatedMissionTime;
    this.frameValues = this.lastFiniteValues;
    this.lastFiniteValues = values;
    if (this.frameListeners.length === 0) return;
    const frame = { step: this._steps, timeMs, values };
    for (const l of this.frameListeners) l(frame);
  }
};
function isNumeric(c) {
  return c.spec.type !== "String";
}
function fromFrame(c, v) {
  return c.spec.type === "boolean" ? v !== 0 : v;
}
var probes = /* @__PURE__ */ new WeakMap();
function finiteProbe(cls) {
  let probe = probes.get(cls);
  if (probe) return probe;
  const body = [];
  for (const [field, spec] of Object.entries(cls.descriptor.variables)) {
    const key = JSON.stringify(field);
    if (spec.type === "double") body.push(`if (!Number.isFinite(m[${key}])) return ${key};`);
    if (spec.type === "double[]") body.push(`for (let i = 0, a = m[${key}]; i < a.length; i++) if (!Number.isFinite(a[i])) return ${key} + '[' + i + ']';`);
  }
  body.push("return null;");
  probe = new Function("m", body.join("\n"));
  probes.set(cls, probe);
  return probe;
}
function collectFiniteChecks(models) {
  return models.map((model) => ({ model, probe: finiteProbe(model.constructor) }));
}
function activeModel(meshes) {
  for (const mesh of meshes) {
    let item = mesh.active;
    for (let depth = 0; item instanceof Mesh && depth <= MAX_MESH_DEPTH; depth++) item = item.active;
    if (item && !(item instanceof Mesh)) return item;
  }
  return void 0;
}

// ../../../tmp/p8/disp.ts
var sets = process.argv.slice(3);
var file = "tests/fixtures/engine-on/input.xml";
var sim = loadSimulation(readFileSync(file, "utf8"), file, { profile: profileByName(process.argv[2]), log: new SimLog("error"), sets });
sim.start();
var p5 = sim.system.models.find((m) => m.name === "05_Pipe");
try {
  for (let i = 1; i <= 200; i++) {
    sim.step();
    if (i <= 3) console.log(i, p5.mfin, p5.pin, p5.pout, p5.tin, p5.qHFlow?.slice?.(0, 3));
  }
  console.log("ok");
} catch (e) {
  console.log(e.message);
}
