import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import './studio.css';
import { App } from './App';

const started = performance.now();
createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
// Time to first render, read by bench/studio (window.__optioFirstRender).
requestAnimationFrame(() => {
  (window as unknown as { __optioFirstRender: number }).__optioFirstRender = performance.now() - started;
});
