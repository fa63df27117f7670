#pragma once
// Runs the `srs` executable as a user would, for the Qt Tests of the command line.
#include <QByteArray>
#include <QProcess>
#include <QStringList>

struct CliRun {
    int exitCode = -1;  ///< -1: crashed or timed out
    QByteArray out, err;
};

inline CliRun runSrs(const QStringList& args, int timeoutMs = 300000) {
    QProcess p;
    p.start(QStringLiteral(SRS_CLI_PATH), args);
    if (!p.waitForFinished(timeoutMs))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}
