// Booking a mission: one typed field per parameter the use case's problem
// declares (prefilled with its default, suggestions from its objects), a day
// and a time. The first field has the focus, so "video call for Ana at 16:00"
// is Book, "ana", "16:00", Book.
import { useId, useState, type FormEvent } from 'react';
import { ApiError } from '../api';
import { bookingRequest, localDate, localOffsetMinutes, type Mission, type MissionRequest, type ParameterField } from './agenda';

interface Props {
  usecase: string;
  problem: string;
  fields: ParameterField[];
  robots: string[];
  onBook: (request: MissionRequest) => Promise<Mission>;
  onDone: (mission: Mission) => void;
  onClose: () => void;
}

export function BookForm({ usecase, problem, fields, robots, onBook, onDone, onClose }: Props) {
  const id = useId();
  const [values, setValues] = useState<Record<string, string>>(() => Object.fromEntries(fields.map((f) => [f.name, f.value])));
  const [date, setDate] = useState(() => localDate(new Date()));
  const [time, setTime] = useState('');
  const [requester, setRequester] = useState('');
  const [robot, setRobot] = useState('');
  const [error, setError] = useState<{ field: string; message: string } | null>(null);
  const [sending, setSending] = useState(false);

  const submit = async (event: FormEvent) => {
    event.preventDefault();
    const checked = bookingRequest({ usecase, problem, values, date, time, offsetMinutes: localOffsetMinutes(date, time || '12:00'), requester, robot }, fields);
    if (!checked.ok) { setError({ field: checked.field, message: checked.message }); return; }
    setSending(true);
    try {
      onDone(await onBook(checked.request));
    } catch (e) {
      // The service names the field it refused: "$.parameters.patient".
      const where = e instanceof ApiError ? String(e.details.where ?? '') : '';
      const field = /^\$\.parameters\.([A-Za-z0-9_-]+)/.exec(where)?.[1] ?? (where.startsWith('$.earliest_start') ? 'time' : '');
      setError({ field, message: e instanceof ApiError ? e.message : 'The service did not answer; try again.' });
    } finally { setSending(false); }
  };

  const described = (field: string) => (error?.field === field ? `${id}-error` : undefined);
  return (
    <form className="book-form" data-testid={`book-form-${usecase}`} aria-label={`Book ${usecase}`} onSubmit={(e) => void submit(e)}
      onKeyDown={(e) => { if (e.key === 'Escape') onClose(); }}>
      {fields.map((f, i) => (
        <label key={f.name} className="field">
          <span>{f.description || f.name} <small>({f.type}{f.required ? ', needed' : ''})</small></span>
          <input data-testid={`book-param-${f.name}`} name={f.name} list={`${id}-${f.name}`} autoFocus={i === 0} required={f.required}
            value={values[f.name] ?? ''} aria-invalid={error?.field === f.name} aria-describedby={described(f.name)}
            onFocus={(e) => e.target.select()} onChange={(e) => setValues((v) => ({ ...v, [f.name]: e.target.value }))} />
          <datalist id={`${id}-${f.name}`}>{f.choices.map((c) => <option key={c} value={c} />)}</datalist>
        </label>
      ))}
      <label className="field">
        <span>Day</span>
        <input type="date" data-testid="book-date" value={date} onChange={(e) => setDate(e.target.value)} />
      </label>
      <label className="field">
        <span>At <small>(empty: as soon as possible)</small></span>
        <input type="time" data-testid="book-time" value={time} autoFocus={fields.length === 0} aria-invalid={error?.field === 'time'}
          aria-describedby={described('time')} onChange={(e) => setTime(e.target.value)} />
      </label>
      <details className="more">
        <summary>More</summary>
        <label className="field">
          <span>Requested by</span>
          <input data-testid="book-requester" value={requester} onChange={(e) => setRequester(e.target.value)} placeholder="e.g. Ana's family" />
        </label>
        {robots.length > 1 && (
          <label className="field">
            <span>Robot</span>
            <select data-testid="book-robot" value={robot} onChange={(e) => setRobot(e.target.value)}>
              <option value="">any that can do it</option>
              {robots.map((r) => <option key={r} value={r}>{r}</option>)}
            </select>
          </label>
        )}
      </details>
      {error && <p className="error" id={`${id}-error`} role="alert" data-testid="book-error">{error.message}</p>}
      <div className="row">
        <button type="submit" className="primary" data-testid="book-submit" disabled={sending}>Book</button>
        <button type="button" data-testid="book-close" onClick={onClose}>Close</button>
      </div>
    </form>
  );
}
