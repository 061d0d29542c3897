"""The errors of the sweep: each message names the file (and where in it) and the problem."""


class SweepError(Exception):
    pass


class StudyError(SweepError):
    """A problem at a place in a study file: path:line:column: message (lines and columns from 1)."""

    def __init__(self, path, line, column, message):
        self.path = path
        self.line = line
        self.column = column
        self.message = message
        where = "%s:%d:%d" % (path, line, column) if column else "%s:%d" % (path, line)
        super().__init__("%s: %s" % (where, message))
