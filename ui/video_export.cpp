#include "ui/video_export.hpp"

#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QObject>

#include "ui/video_encoder.hpp"

namespace catenaria::ui {

bool exportVideo(const SimulationCase& c, const dynamics::SimulationResult& r, const QString& path,
                 const VideoOptions& o, VideoReport* report, QString* error,
                 const std::function<bool(long, long)>& progress) {
    if (r.snapshots.empty()) {
        if (error)
            *error = QObject::tr("video: the run stored no wire snapshots (snapshot rate 0).");
        return false;
    }
    QElapsedTimer timer;
    timer.start();
    VideoEncoder enc;
    if (!enc.open(path, o.width, o.height, o.fps, error))
        return false;
    QImage image(o.width, o.height, QImage::Format_RGB32);
    const long total = static_cast<long>(r.snapshots.size());
    for (long k = 0; k < total; ++k) {
        {
            QPainter painter(&image);
            drawAnimationFrame(painter, image.size(), c, r, static_cast<std::size_t>(k),
                               o.animation);
        }
        if (!enc.addFrame(image, error))
            return false;
        if (progress && !progress(k + 1, total)) {
            enc.finish(nullptr);
            QFile::remove(path);
            if (error)
                *error = QObject::tr("video: cancelled.");
            return false;
        }
    }
    if (!enc.finish(error))
        return false;
    if (report) {
        report->frames = enc.framesWritten();
        report->encodeSeconds = timer.nsecsElapsed() * 1e-9;
        report->codec = enc.codecName();
    }
    return true;
}

}  // namespace catenaria::ui
