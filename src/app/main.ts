/** Entry of the browser MMI (index.html). */
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { App } from './app.js';

new App();
