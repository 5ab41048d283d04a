# Uses the file that uses it.
use "../uses.cbl"
