#include "session_log.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

namespace srs::studio {

SessionLog::SessionLog(QWidget* parent)
    : QWidget(parent), list_(new QListWidget(this)), clear_(new QPushButton(this)) {
    setObjectName(QStringLiteral("sessionLog"));
    list_->setObjectName(QStringLiteral("sessionLogList"));
    list_->setWordWrap(true);
    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    clear_->setObjectName(QStringLiteral("sessionLogClear"));
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(clear_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(list_, 1);
    layout->addLayout(buttons);
    connect(clear_, &QPushButton::clicked, this, &SessionLog::clear);
    retranslate();
}

void SessionLog::retranslate() {
    clear_->setText(tr("Clear"));
}

void SessionLog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void SessionLog::add(Kind kind, const QString& source, const QString& message) {
    if (message.isEmpty())
        return;
    Entry e{QDateTime::currentDateTime(), kind, source, message};
    const QString mark = kind == Kind::Error     ? QStringLiteral("✖")
                         : kind == Kind::Warning ? QStringLiteral("⚠")
                                                 : QStringLiteral("·");
    auto* item = new QListWidgetItem(
        QStringLiteral("%1 %2  %3: %4")
            .arg(e.time.toString(QStringLiteral("HH:mm:ss")), mark, source, message));
    if (kind == Kind::Warning)
        item->setBackground(warningColour());
    else if (kind == Kind::Error)
        item->setBackground(errorColour());
    list_->addItem(item);
    list_->scrollToBottom();
    entries_.push_back(std::move(e));
    emit changed();
}

void SessionLog::clear() {
    list_->clear();
    entries_.clear();
    emit changed();
}

int SessionLog::count(Kind kind) const {
    return int(std::count_if(entries_.begin(), entries_.end(),
                             [kind](const Entry& e) { return e.kind == kind; }));
}

}  // namespace srs::studio
