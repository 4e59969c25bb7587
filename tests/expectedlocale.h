// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QLocale>
#include <QString>

#include <clocale>

// The suite runs some tests a second time under a comma-decimal locale (PIPESTEP_EXPECT_LOCALE
// names it). There the locale must really be in effect, for the C library and for Qt, or a
// pass would prove nothing. Empty when all is as expected.
inline QString expectedLocaleProblem()
{
    const QByteArray expected = qgetenv("PIPESTEP_EXPECT_LOCALE");
    if (expected.isEmpty())
        return {};
    if (!std::setlocale(LC_ALL, ""))
        return QStringLiteral("the locale %1 is not generated here: ./build.sh test generates it")
            .arg(QString::fromLocal8Bit(qgetenv("LC_ALL")));
    if (std::localeconv()->decimal_point != QByteArray(","))
        return QStringLiteral("the C library's decimal point is '%1', not ','")
            .arg(std::localeconv()->decimal_point);
    if (!QLocale::system().name().startsWith(QString::fromLatin1(expected)) ||
        QLocale::system().decimalPoint() != ",")
        return QStringLiteral("Qt's locale is %1").arg(QLocale::system().name());
    return {};
}
