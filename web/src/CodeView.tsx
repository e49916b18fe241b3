// A read-only CodeMirror view with PDDL highlighting; its text follows the model.
import { useEffect, useRef } from 'react';
import { EditorState } from '@codemirror/state';
import { EditorView, lineNumbers } from '@codemirror/view';
import { defaultHighlightStyle, syntaxHighlighting } from '@codemirror/language';
import { pddlLanguage } from './pddl';

export function CodeView({ text, testId }: { text: string; testId: string }) {
  const host = useRef<HTMLDivElement>(null);
  const view = useRef<EditorView | null>(null);
  useEffect(() => {
    if (!host.current) return;
    view.current = new EditorView({
      parent: host.current,
      state: EditorState.create({
        doc: text,
        extensions: [lineNumbers(), pddlLanguage, syntaxHighlighting(defaultHighlightStyle), EditorState.readOnly.of(true),
          EditorView.editable.of(false), EditorView.lineWrapping],
      }),
    });
    return () => view.current?.destroy();
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);
  useEffect(() => {
    const v = view.current;
    if (v && v.state.doc.toString() !== text) v.dispatch({ changes: { from: 0, to: v.state.doc.length, insert: text } });
  }, [text]);
  return <div className="code-view" data-testid={testId} ref={host} />;
}
