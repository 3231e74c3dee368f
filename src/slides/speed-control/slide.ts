import { arcKeysParam } from '../kit/arc-path';
import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';

export default defineSlide({
  id: 'speed-control',
  title: 'Speed Control',
  notes: `Speed control maps parameters such as time to arc length: s is the arc length along the space curve, t is time. The simplest form is constant velocity along the path: s grows in proportion to t, a straight line on the distance–time plot.

Press K to play. The same cursor runs on both panels: the point on the path is exactly the height of the plot at the current t. The dots are equal steps of time; on the path they are evenly spaced because the plot is a straight line. Switch to ease-in/ease-out and watch the dots bunch at both ends of the path, exactly where the plot is flat.

Ask: on the plot, where do you read the speed? (The slope of s(t). Flat means slow, steep means fast; a straight line means constant velocity.)`,
  steps: 1,
  params: {
    guess: choice('', ['', 'even', 'bunched'] as const, 'your prediction'),
    keys: arcKeysParam(),
    profile: choice('constant', ['constant', 'ease'] as const, 'speed curve'),
    marks: int(10, 4, 24, 'equal time steps'),
  },
});
