# use "file.cbl": another file's declarations, relative to this file's folder
# (cbl/compiler/used_files.py). The used files are in golden/used/.
use dexter
use "used/state.cbl"

# its constant, definition and objectives are this file's
run pi_reach|(left)(x_l) until at_left timeout 5
run pi_gm|(left)(x_l) until contact_left timeout 5

use "used/state.cbl"  # W: used-file 'used/state.cbl' is used already
use "used/missing.cbl"  # E: io cannot use 'used/missing.cbl': no such file
use "used/again.cbl"  # E: duplicate 'x_l' is declared in both
use "used/program_only.cbl"  # E: used-file 'used/program_only.cbl' has 2 errors
use "used/typo.cbl"  # E: used-file 'used/typo.cbl' has 1 error
use "used/loop.cbl"  # E: used-file 'used/loop.cbl' has 1 error
const at_left = 1  # E: duplicate 'at_left' is already declared
