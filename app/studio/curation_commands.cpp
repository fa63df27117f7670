#include "curation_commands.hpp"

#include <QCoreApplication>

namespace srs::studio {

namespace {
QString fieldName(SceneField f) {
    switch (f) {
        case SceneField::Name:
            return QCoreApplication::translate("srs::studio::Curation", "Rename");
        case SceneField::Place:
            return QCoreApplication::translate("srs::studio::Curation", "Set place");
        case SceneField::Tags:
            return QCoreApplication::translate("srs::studio::Curation", "Set tags");
        case SceneField::Notes:
            return QCoreApplication::translate("srs::studio::Curation", "Edit notes");
    }
    return {};
}
}  // namespace

EditSceneCommand::EditSceneCommand(CurationSession& session, CurationSession::Handle scene,
                                   SceneField field, std::string before, std::string after)
    : session_(session),
      scene_(std::move(scene)),
      field_(field),
      before_(std::move(before)),
      after_(std::move(after)) {
    setText(QCoreApplication::translate("srs::studio::Curation", "%1 “%2” → “%3”")
                .arg(fieldName(field), QString::fromStdString(before_).left(40),
                     QString::fromStdString(after_).left(40)));
}

void EditSceneCommand::undo() {
    session_.attempt([&] { session_.setField(scene_, field_, before_); });
}

void EditSceneCommand::redo() {
    session_.attempt([&] { session_.setField(scene_, field_, after_); });
}

SceneSetCommand::SceneSetCommand(CurationSession& session, Kind kind,
                                 std::vector<CurationSession::Handle> scenes, bool alreadyDone,
                                 const QString& text)
    : session_(session), kind_(kind), handles_(std::move(scenes)), skipRedo_(alreadyDone) {
    setText(text);
}

void SceneSetCommand::addBack() {
    session_.attempt([&] {
        session_.add(handles_, scenes_);
        scenes_.clear();
    });
}

void SceneSetCommand::takeAway() {
    session_.attempt([&] { scenes_ = session_.remove(handles_); });
}

void SceneSetCommand::undo() {
    kind_ == Kind::Add ? takeAway() : addBack();
}

void SceneSetCommand::redo() {
    if (skipRedo_) {
        skipRedo_ = false;
        return;
    }
    kind_ == Kind::Add ? addBack() : takeAway();
}

ReencodeCommand::ReencodeCommand(
    CurationSession& session, std::vector<EncodingChange> changes,
    std::optional<std::pair<StoredParameters, StoredParameters>> parameters)
    : session_(session), changes_(std::move(changes)), parameters_(std::move(parameters)) {
    setText(QCoreApplication::translate("srs::studio::Curation", "Re-encode %n scene(s)", nullptr,
                                        int(changes_.size())));
}

void ReencodeCommand::write(bool after) {
    session_.attempt([&] {
        std::vector<EncodingUpdate> updates;
        for (const auto& c : changes_)
            updates.push_back(
                {*c.scene, after ? &c.after : &c.before, after ? &c.afterJson : &c.beforeJson});
        std::optional<StoredParameters> parameters;
        if (parameters_)
            parameters = after ? parameters_->second : parameters_->first;
        session_.updateEncodings(updates, parameters);
    });
}

void ReencodeCommand::undo() {
    write(false);
}

void ReencodeCommand::redo() {
    write(true);
}

}  // namespace srs::studio
