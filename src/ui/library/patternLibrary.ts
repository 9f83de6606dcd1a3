// The pattern library: named patterns in categories, searchable by name or notation, each with a
// shareable link. Names and siteswaps are the juggling community's; the descriptions are Cascade's
// own. DOM-free; every entry is checked against the notation library in patternLibrary.test.ts.
import { patternQuery } from '../runtime/urlState';

export type LibraryCategory =
  'basics' | 'showers' | 'tricks' | 'excited' | 'sync' | 'multiplex' | 'passing';

export interface LibraryPattern {
  /** The siteswap as Juggling Lab writes it (passing in its `<...|...>` form). */
  pattern: string;
  name: string;
  category: LibraryCategory;
  /** One sentence for a juggler. */
  description: string;
}

/** The categories in the order the library lists them, with their headings. */
export const LIBRARY_CATEGORIES: readonly { id: LibraryCategory; label: string }[] = [
  { id: 'basics', label: 'Basics' },
  { id: 'showers', label: 'Showers' },
  { id: 'tricks', label: 'Tricks' },
  { id: 'excited', label: 'Excited state' },
  { id: 'sync', label: 'Synchronous' },
  { id: 'multiplex', label: 'Multiplex' },
  { id: 'passing', label: 'Passing' },
];

type Row = readonly [pattern: string, name: string, description: string];

const ROWS: Record<LibraryCategory, readonly Row[]> = {
  basics: [
    [
      '1',
      '1 ball, hand to hand',
      'A single ball handed straight across on every beat; the smallest thing a pair of hands can juggle.',
    ],
    [
      '300',
      '1 ball, cascade timing',
      'One ball thrown as a 3 with two empty beats after it: the first exercise, one throw at a time.',
    ],
    [
      '31',
      '2-ball shower',
      'One ball goes high on a crossing arc while the other is slipped straight back underneath.',
    ],
    [
      '330',
      '2-ball cascade with a gap',
      'The cascade with one of its three balls missing: two throws, then an empty hand for a beat.',
    ],
    [
      '40',
      '2 balls in one hand',
      'The right hand keeps two balls going on its own; the left hand rests.',
    ],
    [
      '42',
      '3 balls: 2 in one hand, 1 held',
      'One hand juggles two balls while the other simply holds the third.',
    ],
    [
      '3',
      '3-ball cascade',
      'The first pattern everyone learns: each throw crosses to the other hand at the same height.',
    ],
    [
      '60',
      '3 balls in one hand',
      'Three balls kept aloft by a single hand, thrown high enough to return to it.',
    ],
    ['4', '4-ball fountain', 'Each hand juggles two balls of its own; no ball ever changes hands.'],
    [
      '80',
      '4 balls in one hand',
      'A demanding one-handed pattern: four balls, all thrown and caught by the right hand.',
    ],
    [
      '5',
      '5-ball cascade',
      'The cascade with five balls: higher and faster, and a milestone for most jugglers.',
    ],
    [
      'a0',
      '5 balls in one hand',
      'Five balls in a single hand; a record-class feat, here as notation to study.',
    ],
    ['6', '6-ball fountain', 'Three balls in each hand, never crossing.'],
    [
      '7',
      '7-ball cascade',
      'Seven crossing throws; far beyond what this simulated body can reach.',
    ],
    ['8', '8-ball fountain', 'Four balls per hand in two separate fountains.'],
    ['9', '9-ball cascade', 'An odd-numbered cascade for the very few who train for it.'],
    ['a', '10-ball fountain', 'Five balls in each hand; the value 10 is written a.'],
    ['b', '11-ball cascade', 'Eleven balls crossing on every throw; written b.'],
    ['c', '12-ball fountain', 'Six balls per hand; written c.'],
    ['d', '13-ball cascade', 'Thirteen crossing throws; written d.'],
  ],
  showers: [
    [
      '51',
      '3-ball shower',
      'Balls circle one way: a high throw from one hand and a quick flat pass back from the other.',
    ],
    [
      '71',
      '4-ball shower',
      'The circle with four balls: high crossing throws and fast zips underneath.',
    ],
    [
      '91',
      '5-ball shower',
      'Five balls travelling round in one direction; each high throw is a 9.',
    ],
    ['b1', '6-ball shower', 'Six balls in a circle; the high throw is an 11.'],
    ['d1', '7-ball shower', 'A seven-ball circle with a value-13 high throw.'],
    ['f1', '8-ball shower', 'An eight-ball circle; the high throw is a 15.'],
    [
      '53',
      '4-ball half shower',
      'Both hands throw crossing balls, one hand a little higher than the other.',
    ],
    ['75', '6-ball half shower', 'Crossing throws at two heights with six balls.'],
    [
      '97',
      '8-ball half shower',
      'The half shower with eight balls: 9s from one hand, 7s from the other.',
    ],
    ['b9', '10-ball half shower', 'Ten balls on two crossing heights, 11s and 9s.'],
    [
      '95',
      '7-ball 95',
      'Crossing throws of 9 and 5, four beats apart in height, with seven balls.',
    ],
    [
      '(4x,2x)',
      '3-ball sync shower',
      'Both hands throw at once: one ball high and across, the other passed flat across.',
    ],
    [
      '(6x,2x)',
      '4-ball sync shower',
      'The simultaneous shower with four balls: a crossing 6 and a flat crossing 2.',
    ],
    [
      '(8x,2x)',
      '5-ball sync shower',
      'Five balls, both hands together: a high crossing 8 and a quick crossing 2.',
    ],
    [
      '(ax,2x)',
      '6-ball sync shower',
      'Six balls thrown in pairs: a crossing 10 paired with a flat cross.',
    ],
    [
      '(8x,4x)',
      '6-ball sync half shower',
      'Both hands cross at once, at two heights, with six balls.',
    ],
  ],
  tricks: [
    [
      '441',
      '3-ball 441',
      'Two same-hand throws and one quick pass: the balls trade places in a tidy loop.',
    ],
    [
      '531',
      '3-ball 531',
      'A high cross, a medium lift and a zip: the heights step down each beat.',
    ],
    [
      '423',
      '3-ball 423',
      'A same-hand 4, a held 2 and a cross: the base rhythm of many arm-movement tricks.',
    ],
    ['522', '3-ball 522', 'One high crossing throw followed by two beats of holding.'],
    ['5241', '3-ball 5241', 'Four throws that mix a cross, a hold, a column and a zip.'],
    [
      '52512',
      '3-ball 52512',
      'A five-beat pattern with two high crosses separated by holds and a zip.',
    ],
    [
      '55500',
      '3-ball flash',
      'All three balls thrown high in a row, leaving both hands empty for a moment.',
    ],
    ['4413', '3-ball 4413', 'Two columns, a zip and a cross before it starts again.'],
    ['45141', '3-ball 45141', 'A five-beat mixture of same-hand 4s, a cross and two zips.'],
    ['6231', '3-ball 6231', 'A tall same-hand throw followed by a hold, a cross and a zip.'],
    ['6312', '3-ball 6312', 'A tall column, then a cross, a zip and a hold.'],
    [
      '73131',
      '3-ball 73131',
      'One very high cross with alternating zips and low crosses beneath it.',
    ],
    ['72312', '3-ball 72312', 'A high cross over a run of holds, crosses and a zip.'],
    ['4440', '3-ball 4440', 'Three columns and a gap: a good warm-up for same-hand throws.'],
    [
      '52413',
      '3-ball 52413',
      'Five different throws in five beats: cross, hold, column, zip, cross.',
    ],
    ['5313', '3-ball 5313', 'A high cross alternating with cascade throws and a zip.'],
    ['53403', '3-ball 53403', 'Crosses of 5 and 3 around a column and an empty beat.'],
    ['5223', '3-ball 5223', 'A high cross, two holds and a cascade throw.'],
    ['5511', '3-ball 5511', 'Two high crosses answered by two quick zips.'],
    ['6316131', '3-ball 6316131', 'A long sequence of tall columns broken up by zips and crosses.'],
    ['552', '4-ball 552', 'Two high crosses and a hold: a friendly first trick with four balls.'],
    ['633', '4-ball 633', 'A tall column followed by two cascade throws.'],
    ['534', '4-ball 534', 'A cross, a lower cross and a column; smooth and popular.'],
    ['642', '4-ball 642', 'Column, column, hold: the throws step down in height.'],
    ['5551', '4-ball 5551', 'Three crossing 5s and a zip; a common bridge to five balls.'],
    [
      '55550',
      '4-ball 55550 (5-ball gap)',
      'The five-ball cascade with one ball missing, so one beat in five is empty.',
    ],
    ['7441', '4-ball 7441', 'A very high cross above two columns and a zip.'],
    ['7531', '4-ball 7531', 'Four beats that step down from a high cross to a zip.'],
    ['6451', '4-ball 6451', 'A column, a 4, a cross and a zip in a compact loop.'],
    ['6631', '4-ball 6631', 'Two tall columns, then a cascade throw and a zip.'],
    ['7333', '4-ball 7333', 'One high cross above three cascade throws.'],
    ['6424', '4-ball 6424', 'Tall and short columns interleaved with a hold.'],
    ['64514', '4-ball 64514', 'A column, a 4, a cross, a zip and another 4.'],
    ['5344', '4-ball 5344', 'A cross, a lower cross and two columns.'],
    ['666600', '4-ball flash', 'Four balls thrown in a row as 6s, then two empty beats.'],
    ['645', '5-ball 645', 'A column, a 4 and a cross: the classic first five-ball trick.'],
    ['744', '5-ball 744', 'A high cross with two columns after it.'],
    ['753', '5-ball 753', 'Three crossing throws that step down by two each beat.'],
    [
      '97531',
      '5-ball 97531 (snake)',
      'Five crossing throws from very high down to a zip, in a long flowing line.',
    ],
    ['66661', '5-ball 66661', 'Four columns and a zip.'],
    ['663', '5-ball 663', 'Two tall columns and a cascade throw.'],
    ['8642', '5-ball 8642', 'Four columns stepping down from 8 to a hold.'],
    ['6662', '5-ball 6662', 'Three tall columns and a hold.'],
    ['7562', '5-ball 7562', 'A high cross, a cross, a column and a hold.'],
    ['75751', '5-ball 75751', 'Alternating 7s and 5s ending in a zip.'],
    ['88441', '5-ball 88441', 'Two very tall columns over two 4s and a zip.'],
    [
      '7777700',
      '5-ball flash',
      'All five balls thrown as 7s in a row, then both hands empty for two beats.',
    ],
    ['756', '6-ball 756', 'A high cross, a cross and a column with six balls.'],
    ['774', '6-ball 774', 'Two high crosses and a column.'],
    ['9555', '6-ball 9555', 'One very high cross over three 5s.'],
    ['9753', '6-ball 9753', 'Four crossing throws stepping down by two.'],
    ['a8642', '6-ball a8642', 'Five columns from a 10 down to a hold.'],
    ['b97531', '6-ball b97531', 'Six crossing throws from an 11 down to a zip: a longer snake.'],
    ['868671', '6-ball 868671', 'A long six-ball sequence of columns and crosses ending in a zip.'],
    ['867', '7-ball 867', 'Column, column, cross: a seven-ball trick for specialists.'],
    ['975', '7-ball 975', 'Three crossing throws stepping down, with seven balls.'],
    ['966', '7-ball 966', 'A very high cross followed by two columns.'],
    ['db97531', '7-ball db97531', 'Seven crossing throws stepping down from a 13 to a zip.'],
  ],
  excited: [
    [
      '504',
      '3-ball 504',
      'A cross, an empty beat and a column; no rotation of it starts from the ground state.',
    ],
    ['612', '3-ball 612', 'A tall column, a zip and a hold, repeated from an excited state.'],
    ['630', '3-ball 630', 'A tall column, a cross and an empty beat.'],
    [
      '711',
      '3-ball 711',
      'A high cross followed by two zips; it needs a transition to enter from the cascade.',
    ],
    ['720', '3-ball 720', 'A high cross, a hold and an empty beat.'],
    ['801', '3-ball 801', 'A very tall column, a gap and a zip.'],
    ['7131', '3-ball 7131', 'High crosses alternating with zips and a low cross.'],
    ['6051', '3-ball 6051', 'A column, a gap, a cross and a zip.'],
    ['7023', '3-ball 7023', 'A high cross, a gap, a hold and a cross.'],
    ['7401', '3-ball 7401', 'A high cross, a column, a gap and a zip.'],
    ['8040', '3-ball 8040', 'A very tall column and a 4 with gaps between them.'],
    ['50505', '3-ball 50505', 'Crossing 5s with empty beats: an odd-period flash-like rhythm.'],
    ['55050', '3-ball 55050', 'Three crossing 5s and two empty beats in every five.'],
    [
      '6161601',
      '3-ball 6161601',
      'Tall columns and zips with one empty beat in a seven-beat cycle.',
    ],
    ['61251', '3-ball 61251', 'A column, a zip, a hold, a cross and a zip.'],
    ['714', '4-ball 714', 'A high cross, a zip and a column.'],
    ['741', '4-ball 741', 'A high cross, a column and a zip.'],
    ['723', '4-ball 723', 'A high cross, a hold and a cross.'],
    ['9151', '4-ball 9151', 'A very high cross and a cross, each followed by a zip.'],
    ['6055', '4-ball 6055', 'A column, a gap and two crosses.'],
    ['7135', '4-ball 7135', 'A high cross, a zip, a low cross and a 5.'],
    ['7702', '4-ball 7702', 'Two high crosses, a gap and a hold.'],
    ['8134', '4-ball 8134', 'A very tall column, a zip, a cross and a column.'],
    ['8404', '4-ball 8404', 'A tall column and two 4s around gaps.'],
    ['8530', '4-ball 8530', 'The heights step down from 8 to an empty beat.'],
    ['726', '5-ball 726', 'A high cross, a hold and a column.'],
    ['771', '5-ball 771', 'Two high crosses and a zip.'],
    ['7166', '5-ball 7166', 'A high cross, a zip and two columns.'],
    ['7571', '5-ball 7571', 'Crosses of 7 and 5 around a zip.'],
    ['8246', '5-ball 8246', 'Columns rising from a hold to a tall 8.'],
    ['8480', '5-ball 8480', 'Tall columns with a 4 and an empty beat.'],
    ['6262', '4-ball 6262', 'Columns of 6 with a hold after each, from an excited state.'],
    [
      '(6x,2x)*',
      '4-ball sync shower, switching sides',
      'The sync shower with the roles of the hands swapped every pair of beats.',
    ],
    [
      '(4,0)',
      '2 balls in one hand, sync timing',
      'One hand juggles two balls in the simultaneous rhythm while the other waits.',
    ],
  ],
  sync: [
    [
      '(4,4)',
      '4-ball sync fountain',
      'Both hands throw together, each to itself, two balls per hand.',
    ],
    ['(6,6)', '6-ball sync fountain', 'Three balls in each hand, thrown at the same moment.'],
    ['(8,8)', '8-ball sync fountain', 'Four balls per hand in simultaneous columns.'],
    ['(a,a)', '10-ball sync fountain', 'Five balls per hand, both hands together.'],
    [
      '(4x,4x)',
      '4-ball sync crossing',
      'Both hands throw at once and every ball crosses to the other side.',
    ],
    ['(6x,6x)', '6-ball sync crossing', 'Simultaneous crossing throws with six balls.'],
    ['(8x,8x)', '8-ball sync crossing', 'Simultaneous crossing throws with eight balls.'],
    [
      '(4,2x)*',
      '3-ball box',
      'One hand throws straight up while the other passes across, then they swap roles.',
    ],
    [
      '(4,2x)(2x,4)',
      '3-ball box, written out',
      'The box with both halves written explicitly instead of with *.',
    ],
    [
      '(4,2)',
      '3 balls: sync column and a hold',
      'One hand throws a 4 to itself while the other holds its ball each time.',
    ],
    [
      '(2x,4x)',
      '3-ball sync cross',
      'A high cross from one hand and a flat cross from the other, at the same moment.',
    ],
    [
      '(2x,2x)',
      '2-ball sync exchange',
      'Two balls swapped between the hands at the same time, low and quick.',
    ],
    [
      '(4,4)(4,0)',
      '3 balls: two up, one up',
      'Two balls go up together, then one, in a steady alternation.',
    ],
    [
      '(4,4)(0,4)',
      '3 balls: two up, one up (other side)',
      'The same alternation with the single throw on the other hand.',
    ],
    [
      '(6x,4)*',
      '5-ball sync: cross and column',
      'One hand crosses a 6 while the other throws a 4 to itself; they swap each time.',
    ],
    [
      '(6,4x)*',
      '5-ball sync: column and cross',
      'A tall column with a crossing 4 beside it, swapping sides.',
    ],
    [
      '(6x,4x)',
      '5-ball sync crossing at two heights',
      'Both hands cross, one higher than the other.',
    ],
    [
      '(6,4)',
      '5-ball sync columns',
      'Two separate one-hand patterns side by side: three balls in one hand, two in the other.',
    ],
    [
      '(4x,6)*',
      '5-ball sync: crossing 4 and column 6',
      'A low cross beside a tall column, swapped every pair.',
    ],
    [
      '(6x,4)(4,6x)',
      '5-ball sync, mirrored by hand',
      'The cross-and-column pattern with the second pair mirrored explicitly.',
    ],
    [
      '(8x,6)*',
      '7-ball sync: cross and column',
      'A high cross beside a tall column, alternating sides.',
    ],
    ['(8,6x)*', '7-ball sync: column and cross', 'A very tall column with a crossing 6 beside it.'],
    [
      '(6x,6x)(2x,2x)',
      '4-ball sync: crosses and exchanges',
      'Two high crossing throws followed by a low swap of both hands.',
    ],
    [
      '(4,6x)(2x,4)*',
      '4-ball sync 8-beat pattern',
      'A longer simultaneous pattern of columns, a high cross and a low cross.',
    ],
    [
      '(6,6)(2x,6x)',
      '5-ball sync: columns then crosses',
      'A pair of tall columns followed by a flat cross and a high cross.',
    ],
    [
      '(4x,6)(6,4x)',
      '5-ball sync, low crosses and columns',
      'Crossing 4s and columns of 6, mirrored on the second pair.',
    ],
    [
      '(8x,4x)(4,4)',
      '5-ball sync: crosses then columns',
      'A high and a low cross, then two columns.',
    ],
    [
      '(4,4)(4x,4x)',
      '4-ball sync: columns then crosses',
      'A pair of columns followed by a pair of crossing throws.',
    ],
    [
      '(6,6)(6x,6x)',
      '6-ball sync: columns then crosses',
      'Tall columns followed by tall crossing throws.',
    ],
    [
      '(8,2x)*',
      '5-ball sync: tall column and flat cross',
      'One hand throws an 8 to itself while the other passes flat across, then they swap.',
    ],
    [
      '(8,4)',
      '6-ball sync columns',
      'Four balls in one hand and two in the other, thrown together.',
    ],
    [
      '(8x,6x)',
      '7-ball sync crossing at two heights',
      'Both hands cross at once, one an 8 and the other a 6.',
    ],
  ],
  multiplex: [
    [
      '24[54]',
      '5-ball multiplex 24[54]',
      'A hold, a column, then a two-ball throw of a 5 and a 4 from one hand.',
    ],
    ['[54]24', '5-ball multiplex [54]24', 'The same sequence starting with the two-ball throw.'],
    [
      '25[75]51',
      '5-ball multiplex 25[75]51',
      'A five-beat pattern around one hand releasing a 7 and a 5 together.',
    ],
    ['4[43]1', '4-ball multiplex 4[43]1', 'A column, a two-ball throw of 4 and 3, and a zip.'],
    ['[43]14', '4-ball multiplex [43]14', 'A two-ball throw, a zip and a column.'],
    ['[43]23', '4-ball multiplex [43]23', 'A two-ball throw, a hold and a cross.'],
    ['[43]1', '4-ball multiplex [43]1', 'A two-ball throw of a 4 and a 3 alternating with a zip.'],
    [
      '[34]1',
      '4-ball multiplex [34]1',
      'The same two-ball throw written in the other order, with a zip.',
    ],
    [
      '3[32]',
      '4-ball multiplex 3[32]',
      'A cascade throw alternating with a 3 and a held 2 from one hand.',
    ],
    ['[32]3', '4-ball multiplex [32]3', 'The two-ball throw first, then a cascade throw.'],
    [
      '[54][22]2',
      '5-ball multiplex [54][22]2',
      'A high two-ball throw, then two held balls and a hold.',
    ],
    [
      '[32]',
      '5-ball multiplex [32]',
      'Every throw sends one ball across as a 3 and keeps one as a 2.',
    ],
    [
      '[33]',
      '6-ball multiplex [33]',
      'Every throw is two balls crossing together: a stacked cascade.',
    ],
    [
      '[42]',
      '6-ball multiplex [42]',
      'Each hand throws a 4 to itself and holds a second ball every time.',
    ],
    ['[44]4', '6-ball multiplex [44]4', 'A pair of columns thrown together, then a single column.'],
    ['[43][32]', '6-ball multiplex [43][32]', 'Two different two-ball throws in turn.'],
    ['[64]4', '7-ball multiplex [64]4', 'A tall and a short column released together, then a 4.'],
    ['[45]1', '5-ball multiplex [45]1', 'A 4 and a 5 released together alternating with a zip.'],
    ['[46]2', '6-ball multiplex [46]2', 'Two columns together, then a hold.'],
    ['[72]3', '6-ball multiplex [72]3', 'A high cross with a held ball, then a cascade throw.'],
    ['3[43]', '5-ball multiplex 3[43]', 'A cascade throw, then a 4 and a 3 released together.'],
    [
      '[63]3',
      '6-ball multiplex [63]3',
      'A tall column and a cross together, then a cascade throw.',
    ],
    ['[54]5', '7-ball multiplex [54]5', 'A 5 and a 4 together, then a single 5.'],
    [
      '(2x,[44x])',
      '5-ball sync multiplex (2x,[44x])',
      'One hand passes flat across while the other throws two balls, one straight and one crossing.',
    ],
    ['([44x],2x)', '5-ball sync multiplex ([44x],2x)', 'The same pattern with the hands swapped.'],
    [
      '(4,[44])(4,0)',
      '4-ball sync multiplex (4,[44])(4,0)',
      'Columns with a two-ball throw every other pair.',
    ],
    [
      '([4x4],2)*',
      '5-ball sync multiplex ([4x4],2)*',
      'A two-ball throw, one crossing, beside a hold, switching sides.',
    ],
    [
      '(2,[44])',
      '5-ball sync multiplex (2,[44])',
      'One hand holds while the other throws two columns together.',
    ],
    [
      '([6x4],2x)*',
      '6-ball sync multiplex ([6x4],2x)*',
      'A high crossing ball and a column released together beside a flat cross.',
    ],
  ],
  passing: [
    [
      '<3p|3p>',
      '6-club ultimates (1-count)',
      'Two jugglers, every throw a pass: six objects in constant exchange.',
    ],
    [
      '<3p|3p><3|3>',
      '6-club 2-count',
      'Pass, self, pass, self: one hand of each juggler passes every other beat.',
    ],
    [
      '<3p|3p><3|3><3|3>',
      '6-club 3-count',
      'A pass every third beat, so passes come alternately from each hand.',
    ],
    [
      '<3p|3p><3|3><3|3><3|3>',
      '6-club 4-count',
      'A pass every fourth beat: a common first pattern for two passers.',
    ],
    ['<3p|3p><3|3><3|3><3|3><3|3>', '6-club 5-count', 'One pass in five beats, alternating hands.'],
    [
      '<3p|3p><3|3><3|3><3|3><3|3><3|3>',
      '6-club 6-count',
      'One pass in six beats: plenty of time for selfs between passes.',
    ],
    [
      '<3p|3p><3p|3p><3|3>',
      '6 clubs: two passes and a self',
      'Two passes in a row, then a single self throw.',
    ],
    [
      '<3p|3p><3|3><3p|3p><3|3><3|3>',
      '6 clubs: a 2-count and a 3-count',
      'A five-beat mix of a 2-count and a 3-count.',
    ],
    [
      '<4p|3><3|4p>',
      '7-club staggered 2-count',
      'Seven objects; each juggler passes a 4 on a different beat from the other.',
    ],
    ['<4p|4p>', '8-club ultimates', 'Eight objects with every throw passed as a 4.'],
    [
      '<4p|4p><4|4>',
      '8-club 2-count',
      'Eight objects: passes of 4 every other beat, selfs in between.',
    ],
    ['<4p|4p><4|4><4|4><4|4>', '8-club 4-count', 'Eight objects with a pass every fourth beat.'],
    [
      '<4p|3><2|3p>',
      '6 clubs: a 4 pass and a 3 pass',
      'One juggler passes a 4 while the other passes a 3 on the next beat.',
    ],
    [
      '<3p|2><2|3p>',
      '5-club staggered 2-count',
      'Five objects; each juggler passes on a different beat and holds between.',
    ],
    ['<5p|5p>', '10-club ultimates', 'Ten objects, every throw a pass of 5.'],
    ['<5p|5p><5|5>', '10-club 2-count', 'Ten objects with a pass every other beat.'],
    ['<5p|5p><5|5><5|5><5|5>', '10-club 4-count', 'Ten objects with a pass every fourth beat.'],
    [
      '<3p|3p><3|3><3|3><3|3><3|3><3|3><3|3>',
      '6-club 7-count',
      'One pass in seven beats, alternating hands.',
    ],
    [
      '<4p|4p><4|4><4|4>',
      '8-club 3-count',
      'Eight objects, a pass every third beat from alternating hands.',
    ],
  ],
};

export const PATTERN_LIBRARY: readonly LibraryPattern[] = LIBRARY_CATEGORIES.flatMap(({ id }) =>
  ROWS[id].map(([pattern, name, description]) => ({ pattern, name, category: id, description })),
);

/**
 * Why the app cannot juggle an entry (it still shows the notation), or null when it tries to.
 * The page's own verdict says the same for multiplexes (`unsupportedReason`) and the notation
 * library reports passing as `unsupported-passing`; this says it before the link is followed.
 */
export function libraryLimitation(entry: LibraryPattern): string | null {
  if (entry.category === 'multiplex')
    return 'multiplex: this body holds one ball per hand, so the app shows the notation but cannot juggle it';
  if (entry.category === 'passing')
    return 'passing: a pattern for two jugglers; the app reads one juggler only, so it cannot show it yet';
  return null;
}

/** The entry's link in the app's URL format (`?pattern=...`, the other settings at their defaults). */
export function libraryLink(entry: LibraryPattern): string {
  return patternQuery(entry.pattern);
}

/** Notation compared without whitespace and case, as the parser ignores whitespace. */
function squash(text: string): string {
  return text.replace(/\s+/g, '').toLowerCase();
}

/**
 * Entries matching every word of the query in their name, category or notation (case-insensitive;
 * notation also without spaces, so `(4, 2x)` finds `(4,2x)*`). An empty query matches everything.
 */
export function searchLibrary(
  query: string,
  entries: readonly LibraryPattern[] = PATTERN_LIBRARY,
): LibraryPattern[] {
  const words = query
    .toLowerCase()
    .split(/\s+/)
    .filter((w) => w !== '');
  const whole = squash(query);
  const label = new Map(LIBRARY_CATEGORIES.map((c) => [c.id, c.label.toLowerCase()]));
  return entries.filter((e) => {
    if (whole !== '' && squash(e.pattern).includes(whole)) return true;
    const text = `${e.name} ${e.category} ${label.get(e.category)} ${e.pattern}`.toLowerCase();
    return words.every((w) => text.includes(w));
  });
}
