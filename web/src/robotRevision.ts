// How often each robot's profile changed while this page is open: a catalogue
// saved here or in another tab (the server's "saved" event of kind robot)
// counts one up, so whatever shows the robot's catalogues reads them again and
// the open use case is checked again against them.
import { useSyncExternalStore } from 'react';

const revisions = new Map<string, number>();
const listeners = new Set<() => void>();

export function robotChanged(robot: string): void {
  revisions.set(robot, (revisions.get(robot) ?? 0) + 1);
  for (const listener of [...listeners]) listener();
}

export function robotRevision(robot: string | undefined): number {
  return robot ? revisions.get(robot) ?? 0 : 0;
}

function subscribe(listener: () => void): () => void {
  listeners.add(listener);
  return () => { listeners.delete(listener); };
}

export function useRobotRevision(robot: string | undefined): number {
  return useSyncExternalStore(subscribe, () => robotRevision(robot));
}
