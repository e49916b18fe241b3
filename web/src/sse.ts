// Server-sent events of one type, parsed and handed over in batches: events
// that arrive within a frame come together, so a burst renders once.
export function batchedEvents<T>(source: EventSource, type: string, accept: (data: unknown) => T | null,
  onBatch: (batch: T[]) => void): () => void {
  let pending: T[] = [];
  let scheduled = false;
  const flush = () => {
    scheduled = false;
    const batch = pending;
    pending = [];
    if (batch.length) onBatch(batch);
  };
  source.addEventListener(type, (event) => {
    let item: T | null;
    try {
      item = accept(JSON.parse((event as MessageEvent).data));
    } catch {
      return;  // not JSON: the next event still comes
    }
    if (item === null) return;
    pending.push(item);
    if (!scheduled) { scheduled = true; window.setTimeout(flush, 16); }
  });
  return flush;
}
