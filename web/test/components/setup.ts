// Set-up of the component tests: how long a query waits for what a real studio
// answers (rules read, use cases compiled) on a loaded machine. An upper
// bound, not a pace: a query returns as soon as its element is there.
import { configure } from '@testing-library/react';

configure({ asyncUtilTimeout: 10000 });
