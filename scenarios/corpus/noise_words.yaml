# Words the noise model of the noisy corpus draws on (scenarios/corpus/perturb.py). The noise
# imitates typed and transcribed speech; it is not tuned to any corrector.
format: fetch-corpus-noise/1

# spoken hesitations, inserted before a word
fillers: ["um", "uh", "you know", "I think", "like", "um,", "uh,", "you know,", "er", "so"]

# words people repeat or restart on ("the, the table", "go- go forward")
repeatable: [the, go, on, to, turn, take, in, walk, a, and, is, it, you, then, left, right,
             door, into, of]

# contractions of careful speech (regular expressions over the text)
contractions:
  - ["\\byou will\\b", "you'll"]
  - ["\\bYou will\\b", "You'll"]
  - ["\\bit is\\b", "it's"]
  - ["\\byou are\\b", "you're"]
  - ["\\bthere is\\b", "there's"]

# speech recognition: a word heard as another that sounds the same or nearly so
# (each entry: the word, then what it may be transcribed as)
homophones:
  to: [too, two]
  too: [to, two]
  two: [to, too]
  for: [four, fore]
  right: [write, rite]
  there: [their, they're]
  their: [there]
  through: [threw, thru]
  your: [you're, yore]
  you're: [your]
  you'll: [yule, you will]
  know: [no]
  way: [weigh]
  see: [sea]
  hall: [haul]
  hallway: [hall way]
  bedroom: [bed room]
  straight: [strait]
  forward: [foreword, forwards]
  left: [lift, loft]
  find: [fined]
  steps: [step]
  couch: [coach]
  chair: [share]
  table: [tabled, cable]
  desk: [disk]
  mug: [mud]
  bed: [bad]
  in: [and, an]
  on: ["an", "in"]
  and: [an, in]
  the: [a, that]
  a: [the, uh]
  will: [well]
  take: [make]
  turn: [term]
  room: [rum]
  door: [drawer]
  side: [sighed]
  ahead: [a head]
  behind: [be hind]
  next: [neck]
  front: [font]
  counter: [encounter]
  kitchen: [chicken]
  living: [leaving]

# short words a transcript drops ("go down [the] hall", "take [a] right")
droppable: [the, a, to, of, your, then, and, is, you]

# typing: keys next to each other on a QWERTY keyboard
keyboard_neighbours:
  a: qwsz
  b: vghn
  c: xdfv
  d: serfcx
  e: wsdr
  f: drtgvc
  g: ftyhbv
  h: gyujnb
  i: ujko
  j: huikmn
  k: jiolm
  l: kop
  m: njk
  n: bhjm
  o: iklp
  p: ol
  q: wa
  r: edft
  s: awedxz
  t: rfgy
  u: yhji
  v: cfgb
  w: qase
  x: zsdc
  y: tghu
  z: asx
