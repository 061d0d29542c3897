"""Number and attribute reading shared by the URDF, scene and .ssd readers: every bad value is
an error naming the file, the element and the attribute."""

import math

from .errors import ReplayError


def where(source, element):
    name = element.get("name")
    return "%s: <%s%s>" % (source, element.tag, ' name="%s"' % name if name else "")


def numbers(source, element, attr, count, default=None):
    text = element.get(attr)
    if text is None:
        if default is None:
            raise ReplayError("%s: missing attribute '%s'" % (where(source, element), attr))
        return tuple(default)
    try:
        values = tuple(float(v) for v in text.split())
    except ValueError:
        raise ReplayError("%s: attribute '%s': unparsable number in '%s'" % (where(source, element), attr, text)) from None
    if len(values) != count:
        raise ReplayError("%s: attribute '%s' must be %d number%s, got '%s'"
                          % (where(source, element), attr, count, "" if count == 1 else "s", text))
    if not all(math.isfinite(v) for v in values):
        raise ReplayError("%s: attribute '%s': non-finite number in '%s'" % (where(source, element), attr, text))
    return values


def positive(source, element, attr):
    (value,) = numbers(source, element, attr, 1)
    if not value > 0.0:
        raise ReplayError("%s: attribute '%s' must be positive, got %g" % (where(source, element), attr, value))
    return value


def local_name(tag):
    """The tag without its namespace: {uri}Name -> Name."""
    return tag.rsplit("}", 1)[-1]
