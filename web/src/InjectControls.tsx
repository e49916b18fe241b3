// Event injection into a running simulation: one control per variable of the
// robot's Variables.csv, fitting its type (a switch for bool, a number field,
// a text field, a choice of the enum's values), and making the running
// command fail or hang. What follows shows in the timeline.
import { useState } from 'react';
import { checkValue, type Variable } from './runs';
import type { Injection } from './runsApi';

interface Props {
  variables: Variable[];
  values: Record<string, string>;   // the latest value the robot reported
  commandRunning: boolean;
  disabled: boolean;
  onInject: (injection: Injection) => Promise<string | null>;
}

function VariableControl({ variable, value, disabled, onInject }: { variable: Variable; value: string | undefined; disabled: boolean; onInject: Props['onInject'] }) {
  const [text, setText] = useState('');
  const [problem, setProblem] = useState<string | null>(null);
  const id = `inject-${variable.name}`;
  const send = async (raw: string) => {
    const wrong = checkValue(variable.type, raw);
    setProblem(wrong);
    if (wrong) return;
    const typed: string | number | boolean = variable.type.kind === 'bool' ? raw.toLowerCase() === 'true'
      : variable.type.kind === 'int' || variable.type.kind === 'float' ? Number(raw) : raw;
    const error = await onInject({ variable: variable.name, value: typed });
    setProblem(error);
    if (!error) setText('');
  };
  const label = (
    <span className="var-name" title={variable.description}>
      {variable.name}{variable.report === 'event' && <small> (event)</small>}
      {value !== undefined && <small className="current" data-testid={`${id}-current`}> = {value}</small>}
    </span>
  );
  let control;
  switch (variable.type.kind) {
    case 'bool': {
      const on = value?.toLowerCase() === 'true';
      control = (
        <button role="switch" aria-checked={on} aria-label={`${variable.name}: ${on ? 'true' : 'false'}; press to set it ${on ? 'false' : 'true'}`}
          data-testid={id} className={`switch ${on ? 'on' : ''}`} disabled={disabled} onClick={() => void send(on ? 'false' : 'true')}>
          <span className="knob" aria-hidden="true" />{on ? 'true' : 'false'}
        </button>
      );
      break;
    }
    case 'enum':
      control = (
        <select data-testid={id} aria-label={`Set ${variable.name}`} disabled={disabled} value=""
          onChange={(e) => { if (e.target.value) void send(e.target.value); }}>
          <option value="">set to…</option>
          {variable.type.values.map((v) => <option key={v} value={v}>{v}</option>)}
        </select>
      );
      break;
    default: {
      const numeric = variable.type.kind === 'int' || variable.type.kind === 'float';
      control = (
        <span className="row">
          <input data-testid={id} aria-label={`New value of ${variable.name}`} type={numeric ? 'number' : 'text'}
            step={variable.type.kind === 'int' ? 1 : 'any'} value={text} disabled={disabled}
            aria-invalid={problem !== null} aria-describedby={problem ? `${id}-problem` : undefined}
            onChange={(e) => setText(e.target.value)} onKeyDown={(e) => { if (e.key === 'Enter') void send(text); }} />
          <button data-testid={`${id}-set`} disabled={disabled} onClick={() => void send(text)}>Set</button>
        </span>
      );
    }
  }
  return (
    <li className="inject-variable">
      {label}
      {control}
      {problem && <div className="problem" id={`${id}-problem`} role="alert" data-testid={`${id}-problem`}>{problem}</div>}
    </li>
  );
}

export function InjectControls({ variables, values, commandRunning, disabled, onInject }: Props) {
  const [problem, setProblem] = useState<string | null>(null);
  const command = async (kind: 'fail' | 'hang') => setProblem(await onInject({ command: kind }));
  return (
    <section className="inject" data-testid="inject-controls" aria-label="Change the simulated world">
      <h3>Change the world</h3>
      <p className="help">As if the robot sensed it: the run reacts as it would to the real robot.</p>
      {variables.length === 0 ? <p className="empty">The robot declares no variables (Variables.csv).</p> : (
        <ul className="inject-variables" data-testid="inject-variables">
          {variables.map((v) => <VariableControl key={v.name} variable={v} value={values[v.name]} disabled={disabled} onInject={onInject} />)}
        </ul>
      )}
      <div className="row">
        <button data-testid="inject-command-fail" disabled={disabled || !commandRunning} onClick={() => void command('fail')}
          title="The command the robot runs now fails">Make the command fail</button>
        <button data-testid="inject-command-hang" disabled={disabled || !commandRunning} onClick={() => void command('hang')}
          title="The command the robot runs now never answers (its timeout applies)">Make it hang</button>
      </div>
      {problem && <div className="problem" role="alert" data-testid="inject-command-problem">{problem}</div>}
    </section>
  );
}
