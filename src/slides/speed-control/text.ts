import { messages } from '../../i18n';

/** What the deck shows of slide `speed-control` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/speed-control/text', {
  title: 'Speed Control',
  notes: `Speed control maps parameters such as time to arc length: s is the arc length along the space curve, t is time. The simplest form is constant velocity along the path: s grows in proportion to t, a straight line on the distance–time plot.

Press K to play. The same cursor runs on both panels: the point on the path is exactly the height of the plot at the current t. The dots are equal steps of time; on the path they are evenly spaced because the plot is a straight line. Switch to ease-in/ease-out and watch the dots bunch at both ends of the path, exactly where the plot is flat.

Ask: on the plot, where do you read the speed? (The slope of s(t). Flat means slow, steep means fast; a straight line means constant velocity.)`,
});
