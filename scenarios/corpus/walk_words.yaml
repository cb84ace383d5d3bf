# The words the corpus's route walker reads a motion phrase by (scenarios/corpus/walk.py).
# A phrase with a side word turns; then, in this order of precedence: "halfway"/"middle"
# walks to the room's middle, an enter word passes the door ahead, a few-steps phrase
# walks FEW_STEPS_M, a forward word (without a side word) walks until the next cue.
format: fetch-corpus-walk-words/1
turn_sides: [left, right]
# "turn around", "about turn": 180 deg (needs one of these with "around")
around: {word: around, with: [turn, about]}
halfway: [halfway, middle]
enter: [through, into, enter, door, doorway, inside]
forward: [forward, straight, ahead, down, continue, keep, walk, go, head, proceed, move]
few_steps: ["a few steps", "a couple of steps", "a couple steps", "a little", "a bit",
            "a step or two"]
# "go forward to the wall": what stops the robot must be a wall
to_wall: wall
# "the second door on the left": which of the doors on that side, counted from the robot
ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5}
