#include "db/safe_name.hpp"

#include <QRegularExpression>

namespace catenaria::db {
namespace {

bool forbidden(QChar ch) {
    const auto cat = ch.category();
    return ch.unicode() < 32 || ch.unicode() == 127 || cat == QChar::Other_Control ||
           cat == QChar::Other_Format || cat == QChar::Separator_Line ||
           cat == QChar::Separator_Paragraph || QStringLiteral("/\\:*?\"<>|").contains(ch);
}

QString trimDotsAndSpaces(QString s) {
    while (!s.isEmpty() && (s.front() == '.' || s.front() == ' '))
        s.remove(0, 1);
    while (!s.isEmpty() && (s.back() == '.' || s.back() == ' '))
        s.chop(1);
    return s;
}

}  // namespace

QString safePathName(const QString& name, const QString& fallback) {
    QString out;
    out.reserve(name.size());
    for (qsizetype i = 0; i < name.size(); ++i) {
        const QChar ch = name[i];
        if (ch.isHighSurrogate() && i + 1 < name.size() && name[i + 1].isLowSurrogate()) {
            out += ch;
            out += name[++i];
        } else if (ch.isSurrogate()) {
            out += '-';  // a lone half of a pair is no character
        } else {
            out += forbidden(ch) ? QChar('-') : ch;
        }
    }
    out = trimDotsAndSpaces(out.simplified());
    // At most kMaxSafeNameBytes in UTF-8, cut between characters.
    qsizetype bytes = 0, keep = 0;
    for (qsizetype i = 0; i < out.size(); ++i) {
        const char32_t u = out[i].isHighSurrogate() && i + 1 < out.size()
                               ? QChar::surrogateToUcs4(out[i], out[i + 1])
                               : out[i].unicode();
        const int n = u < 0x80 ? 1 : u < 0x800 ? 2 : u < 0x10000 ? 3 : 4;
        if (bytes + n > kMaxSafeNameBytes)
            break;
        bytes += n;
        if (u >= 0x10000)
            ++i;
        keep = i + 1;
    }
    out = trimDotsAndSpaces(out.left(keep));
    static const QRegularExpression reserved(
        QStringLiteral("^(CON|PRN|AUX|NUL|COM[1-9]|LPT[1-9])(\\.|$)"),
        QRegularExpression::CaseInsensitiveOption);
    const auto m = reserved.match(out);
    if (m.hasMatch())
        out.insert(m.capturedLength(1), '_');
    return out.isEmpty() ? fallback : out;
}

}  // namespace catenaria::db
