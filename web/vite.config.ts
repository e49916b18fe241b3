import { defineConfig } from 'vitest/config';
import react from '@vitejs/plugin-react';

// The studio is served by `optio studio` from web/dist; `npm run dev` proxies the API to it.
export default defineConfig({
  plugins: [react()],
  build: {
    outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 400,
    // One chunk per heavy library, so the first screen loads React and the
    // studio only; the drawing, the PDDL viewers and the layout come when used
    // (React.lazy / import() in App.tsx and BottomPanel.tsx). Vite 8 bundles
    // with Rolldown, whose codeSplitting groups replace Rollup's manualChunks.
    rolldownOptions: {
      output: {
        codeSplitting: {
          groups: [
            { name: 'react', test: /node_modules[\\/](react|react-dom|scheduler)[\\/]/ },
            { name: 'xyflow', test: /node_modules[\\/](@xyflow|d3-[a-z]+|classcat|zustand|use-sync-external-store)[\\/]/ },
            { name: 'codemirror', test: /node_modules[\\/](@codemirror|@lezer|style-mod|w3c-keyname|crelt|@marijn)[\\/]/ },
            { name: 'dagre', test: /node_modules[\\/]@dagrejs[\\/]/ },
          ],
        },
      },
    },
  },
  server: { proxy: { '/api': 'http://127.0.0.1:8080' } },
  // Two projects: the logic in Node, and the component tests in jsdom, each
  // component test file rendering against its own real optio studio
  // (test/components/studio.ts). isolate: false runs a worker's files in one
  // module graph (React, jsdom, Testing Library load once, not per file),
  // which halves the CPU time of `npm test`; a test file must therefore leave
  // no state behind (the studio helper restores fetch, cleanup unmounts).
  test: {
    projects: [
      { extends: true, test: { name: 'node', environment: 'node', isolate: false, include: ['src/**/*.test.ts', 'test/*.test.ts'] } },
      // The limits bound the waits for a real studio's answers on a loaded machine; nothing waits for them to pass.
      {
        extends: true,
        test: {
          name: 'components', environment: 'jsdom', isolate: false, include: ['test/components/**/*.test.tsx'], setupFiles: ['test/components/setup.ts'],
          testTimeout: 30000, hookTimeout: 30000, expect: { poll: { timeout: 10000 } },
        },
      },
    ],
  },
});
