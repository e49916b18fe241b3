// Numeric goals of a problem or of the fallback, such as
// "(>= (battery_level) 20)": they stand in the same goals list as the goal
// facts (docs/usecase-format.md) and are entered with the form of a box's
// numeric conditions (function, comparison, value).
import { NumberForm, NumberList } from './NumberForm';
import type { UseCase } from './model';

// A comparison, not a fact: its head is <, <=, =, >= or >, as the reader tells them apart.
export const isNumericGoal = (text: string) => /^[\s(]*[<>=]/.test(text);
export const goalFacts = (goals: readonly string[]) => goals.filter((g) => !isNumericGoal(g));

interface Props {
  model: UseCase;
  goals: readonly string[];  // the whole goals list, facts included
  testId: string;
  onChange: (goals: string[]) => void;
}

export function GoalNumbers({ model, goals, testId, onChange }: Props) {
  const numbers = goals.filter(isNumericGoal);
  return (
    <>
      <NumberList items={numbers} testId={`${testId}-list`} onRemove={(i) => onChange(goals.filter((g) => g !== numbers[i]))} />
      <NumberForm model={model} kind="condition" testId={`${testId}-form`} onAdd={(text) => { if (!goals.includes(text)) onChange([...goals, text]); }} />
    </>
  );
}
