// Fuzz target: any bytes as a measured contact-force record (CSV, docs/measurements.md), read
// by readMeasuredRecord from a file as `catenaria-cli compare` and the GUI do.
#include <unistd.h>

#include <QFile>
#include <QString>
#include <cstddef>
#include <cstdint>

#include "db/measured_record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const QString path =
        QStringLiteral("/tmp/catenaria-fuzz-measured-%1.csv").arg(::getpid());
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return 0;
        f.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size));
    }
    (void)catenaria::db::readMeasuredRecord(path);
    return 0;
}
