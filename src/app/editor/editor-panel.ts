/**
 * File → Edit input: the input's XML in CodeMirror 6, with completion from the descriptors
 * (completion.ts) and the diagnostics of the project's own reader and builder, as `osk-sim`
 * would print them, a moment after typing stops. Apply loads the edited text into the
 * simulator; Download saves it. The document keeps the file's line endings, so an unmodified
 * file is saved byte for byte.
 */
import { basicSetup, EditorView } from 'codemirror';
import { Compartment, EditorState, Text } from '@codemirror/state';
import { xml } from '@codemirror/lang-xml';
import { autocompletion, type CompletionContext, type CompletionResult } from '@codemirror/autocomplete';
import { setDiagnostics, type Diagnostic as CmDiagnostic } from '@codemirror/lint';
import type { Catalogue, Diagnostic } from '../../../worker/protocol.js';
import type { Panel, PanelFrame } from '../panels.js';
import type { Studio } from '../schematic/studio.js';
import { button } from '../dom.js';
import { complete } from './completion.js';
import { editorState, lineSeparatorOf } from './document.js';
import './editor.css';

/** A reader diagnostic as a CodeMirror one, on the document it was found in. */
export function toCmDiagnostic(d: Diagnostic, doc: Text): CmDiagnostic {
  const line = doc.line(Math.min(Math.max(d.line, 1), doc.lines));
  const from = Math.min(line.from + d.column - 1, line.to);
  return { from, to: Math.max(from, Math.min(line.from + d.endColumn - 1, line.to)), severity: 'error', message: d.message, source: 'osk-sim' };
}

export class EditorPanel implements Panel {
  private readonly view: EditorView;
  private readonly separator = new Compartment();
  private readonly problems: HTMLElement;
  private readonly state: HTMLElement;
  private catalogue: Catalogue | undefined;
  private readonly unsubscribe: (() => void)[] = [];

  constructor(
    frame: PanelFrame,
    private readonly studio: Studio,
  ) {
    const bar = document.createElement('div');
    bar.className = 'editor-bar';
    this.state = document.createElement('span');
    this.state.className = 'editor-state';
    this.state.dataset['testid'] = 'editor-state';
    bar.append(
      button('Apply', 'editor-apply', 'Load the edited input into the simulator', () => studio.apply()),
      button('Download', 'editor-download', 'Save the edited input', () => studio.download()),
      this.state,
    );
    this.problems = document.createElement('div');
    this.problems.className = 'editor-problems';
    this.problems.dataset['testid'] = 'editor-diagnostics';
    this.problems.setAttribute('role', 'status');
    const host = document.createElement('div');
    host.className = 'editor-host';
    host.dataset['testid'] = 'editor';
    frame.body.append(bar, host, this.problems);
    void studio.catalogue().then(({ catalogue }) => (this.catalogue = catalogue));
    const extensions = [
      basicSetup,
      xml(),
      autocompletion({ override: [(ctx) => this.complete(ctx)], activateOnTyping: true }),
      EditorView.updateListener.of((u) => {
        if (u.docChanged) studio.setText(u.state.sliceDoc(), 'editor');
      }),
      EditorView.theme({ '&': { height: '100%' }, '.cm-scroller': { fontFamily: 'var(--mono)' } }, { dark: true }),
    ];
    this.view = new EditorView({ state: editorState(studio.text, extensions, this.separator), parent: host });
    this.unsubscribe.push(
      studio.onText((origin) => {
        if (origin !== 'editor') this.follow(studio.text, origin === 'load');
        this.showState();
      }),
      studio.onAnalysis((a) => this.showDiagnostics(a.diagnostics, a.text)),
    );
    if (studio.analysis) this.showDiagnostics(studio.analysis.diagnostics, studio.analysis.text);
    this.showState();
  }

  private complete(ctx: CompletionContext): CompletionResult | null {
    if (!this.catalogue) return null;
    const r = complete(ctx.state.doc.toString(), ctx.pos, this.catalogue);
    if (!r) return null;
    return { from: r.from, options: r.options.map((o) => ({ label: o.label, type: o.type, ...(o.detail && { detail: o.detail }), ...(o.info && { info: o.info }) })), validFor: /^[\w.$-]*$/ };
  }

  /** Shows a text that changed elsewhere (the schematic, a load) as the smallest edit. */
  private follow(text: string, replace: boolean): void {
    if (this.view.state.sliceDoc() === text) return;
    if (replace) {
      this.view.dispatch({ effects: this.separator.reconfigure(EditorState.lineSeparator.of(lineSeparatorOf(text))) });
    }
    // Compared line-joined by "\n", as CodeMirror counts positions (a line break is one).
    const old = this.view.state.doc.toString();
    const lines = text.split(this.view.state.lineBreak);
    text = lines.join('\n');
    let start = 0;
    while (start < old.length && start < text.length && old[start] === text[start]) start++;
    let end = 0;
    while (end < old.length - start && end < text.length - start && old[old.length - 1 - end] === text[text.length - 1 - end]) end++;
    this.view.dispatch({ changes: { from: start, to: old.length - end, insert: Text.of(text.slice(start, text.length - end).split('\n')) } });
  }

  private showDiagnostics(diagnostics: readonly Diagnostic[], text: string): void {
    const doc = this.view.state.doc;
    // A check of an older text would mark the wrong places; the next one is coming.
    if (this.view.state.sliceDoc() !== text) return;
    this.view.dispatch(setDiagnostics(this.view.state, diagnostics.map((d) => toCmDiagnostic(d, doc))));
    this.problems.replaceChildren(
      ...diagnostics.map((d) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.className = 'editor-problem';
        b.dataset['line'] = String(d.line);
        b.textContent = `line ${d.line}, column ${d.column}: ${d.message}`;
        b.addEventListener('click', () => {
          const at = toCmDiagnostic(d, this.view.state.doc);
          this.view.dispatch({ selection: { anchor: at.from, head: at.to }, scrollIntoView: true });
          this.view.focus();
        });
        return b;
      }),
    );
    this.problems.classList.toggle('ok', diagnostics.length === 0);
    if (diagnostics.length === 0) this.problems.textContent = 'No problems: osk-sim loads this input.';
  }

  private showState(): void {
    this.state.textContent = `${this.studio.file || 'untitled'}${this.studio.dirty ? ' — unsaved changes' : ''}${this.studio.live ? ' — running' : ''}`;
    this.state.dataset['dirty'] = String(this.studio.dirty);
  }

  draw(): void {}
  resize(): void {}

  dispose(): void {
    for (const u of this.unsubscribe) u();
    this.view.destroy();
  }
}
