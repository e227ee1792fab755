// Fixture: a file that includes a Qt header, to show the Qt-free check can fail.
#include <QString>
