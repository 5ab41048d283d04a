"""Learning failures: a schema that is not well formed, an experience file that cannot be read."""

from __future__ import annotations

from cbl.errors import CblError


class LearningError(CblError):
    """Schema structured learning could not go on."""


class SchemaError(LearningError):
    """An abstract schema breaks a rule of section 6.3-6.5; ``problems`` lists every one found.

    Attributes:
        problems: one readable sentence per broken rule, in the order they were checked.
    """

    def __init__(self, problems: list[str]):
        self.problems = list(problems)
        super().__init__("; ".join(self.problems))


class ExperienceError(LearningError):
    """An experience file is damaged other than in its last line, or belongs to another run.

    Attributes:
        path: the file.
        line: 1-based line number of the damage, when it is one line.
    """

    def __init__(self, message: str, path: str, line: int | None = None):
        self.path = path
        self.line = line
        where = f"{path}:{line}" if line is not None else path
        super().__init__(f"{where}: {message}")
