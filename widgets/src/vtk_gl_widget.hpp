#pragma once
// The Qt 6 bridge to VTK (VTK's own Qt module is Qt 5 on Debian 12; docs/scene3d.md):
// a QOpenGLWidget that renders a vtkGenericOpenGLRenderWindow into its framebuffer and
// forwards the mouse to a vtkGenericRenderWindowInteractor. Private to the widgets
// library (SceneCloudView is its one user).
#include <QSurfaceFormat>

namespace srs::widgets {

/// The OpenGL format VTK's renderer needs: 3.2 core, double-buffered, 8-bit RGBA, 24-bit
/// depth, 8-bit stencil, no multisampling.
inline QSurfaceFormat vtkSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setAlphaBufferSize(8);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(0);
    return format;
}

}  // namespace srs::widgets

#ifdef SRS_WITH_VTK
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkSmartPointer.h>
#include <QMouseEvent>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <QWheelEvent>
#include <vector>

namespace srs::widgets {

/// A QOpenGLWidget that renders a vtkGenericOpenGLRenderWindow into its
/// framebuffer and forwards the mouse to a vtkGenericRenderWindowInteractor.
class VtkGlWidget final : public QOpenGLWidget {
  public:
    VtkGlWidget(vtkGenericOpenGLRenderWindow* window, QWidget* parent)
        : QOpenGLWidget(parent), window_(window) {
        setObjectName(QStringLiteral("sceneCloudGl"));
        setFormat(vtkSurfaceFormat());
        setFocusPolicy(Qt::StrongFocus);
        setMouseTracking(false);
        window_->SetReadyForRendering(false);
        window_->SetFrameBlitModeToNoBlit();  // we blit into Qt's framebuffer ourselves
        window_->SetForceMaximumHardwareLineWidth(1);
        window_->SetMultiSamples(0);
        window_->SetOwnContext(false);
        callback_->SetClientData(this);
        callback_->SetCallback(&VtkGlWidget::onWindowEvent);
        for (const unsigned long event :
             {static_cast<unsigned long>(vtkCommand::WindowMakeCurrentEvent),
              static_cast<unsigned long>(vtkCommand::WindowIsCurrentEvent),
              static_cast<unsigned long>(vtkCommand::WindowSupportsOpenGLEvent),
              static_cast<unsigned long>(vtkCommand::WindowIsDirectEvent),
              static_cast<unsigned long>(vtkCommand::WindowFrameEvent)})
            observers_.push_back(window_->AddObserver(event, callback_));
        interactor_->SetRenderWindow(window_);
        interactor_->SetInteractorStyle(style_);
        interactor_->EnableRenderOff();  // a render request becomes update()
        renderObserver_ = interactor_->AddObserver(vtkCommand::RenderEvent, callback_);
        interactor_->Initialize();
    }

    ~VtkGlWidget() override {
        release();
        interactor_->RemoveObserver(renderObserver_);
        for (const unsigned long id : observers_)
            window_->RemoveObserver(id);
    }

    /// Frees VTK's GL resources while the context still exists.
    void release() {
        if (!initialized_)
            return;
        initialized_ = false;
        if (context() && context()->isValid()) {
            makeCurrent();
            window_->Finalize();
            doneCurrent();
        }
    }

    std::function<void(QPointF)> onClick;
    std::function<void()> beforeRender;  ///< runs with the final size, before each frame

  protected:
    void initializeGL() override {
        connect(
            context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { release(); },
            Qt::DirectConnection);
        updateSize();
        window_->SetReadyForRendering(true);
        initialized_ = window_->InitializeFromCurrentContext();
        window_->SetReadyForRendering(false);
    }

    void resizeGL(int, int) override { updateSize(); }

    void paintGL() override {
        if (!initialized_)
            return;
        updateSize();
        vtkOpenGLState* state = window_->GetState();
        window_->SetReadyForRendering(true);
        state->Reset();  // Qt changed the GL state since the last frame
        state->Push();
        state->vtkglDepthFunc(GL_LEQUAL);
        if (beforeRender)
            beforeRender();
        window_->Render();
        state->Pop();
        window_->SetReadyForRendering(false);

        vtkOpenGLFramebufferObject* display = window_->GetDisplayFramebuffer();
        if (!display)
            return;
        QOpenGLExtraFunctions* f = context()->extraFunctions();
        const int* size = window_->GetSize();
        f->glBindFramebuffer(GL_READ_FRAMEBUFFER, display->GetFBOIndex());
        f->glReadBuffer(GL_COLOR_ATTACHMENT0);
        f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
        const GLenum target = GL_COLOR_ATTACHMENT0;
        f->glDrawBuffers(1, &target);
        f->glDisable(GL_SCISSOR_TEST);
        f->glBlitFramebuffer(0, 0, size[0], size[1], 0, 0, size[0], size[1], GL_COLOR_BUFFER_BIT,
                             GL_NEAREST);
        // VTK leaves alpha < 1 where it blended; Qt composes with it: force 1.
        f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
        f->glClearColor(0.f, 0.f, 0.f, 1.f);
        f->glClear(GL_COLOR_BUFFER_BIT);
        f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        f->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    }

    void mousePressEvent(QMouseEvent* event) override {
        press_ = event->position();
        dragged_ = false;
        setEventInformation(event->position(), event->modifiers(), event->type());
        switch (event->button()) {
            case Qt::LeftButton:
                interactor_->LeftButtonPressEvent();
                break;
            case Qt::RightButton:
                interactor_->RightButtonPressEvent();
                break;
            case Qt::MiddleButton:
                interactor_->MiddleButtonPressEvent();
                break;
            default:
                break;
        }
        event->accept();
    }

    void mouseDoubleClickEvent(QMouseEvent* event) override { mousePressEvent(event); }

    void mouseMoveEvent(QMouseEvent* event) override {
        if ((event->position() - press_).manhattanLength() > 3.0)
            dragged_ = true;
        setEventInformation(event->position(), event->modifiers(), event->type());
        interactor_->MouseMoveEvent();
        event->accept();
    }

    void mouseReleaseEvent(QMouseEvent* event) override {
        setEventInformation(event->position(), event->modifiers(), event->type());
        switch (event->button()) {
            case Qt::LeftButton:
                interactor_->LeftButtonReleaseEvent();
                if (!dragged_ && onClick)
                    onClick(event->position());
                break;
            case Qt::RightButton:
                interactor_->RightButtonReleaseEvent();
                break;
            case Qt::MiddleButton:
                interactor_->MiddleButtonReleaseEvent();
                break;
            default:
                break;
        }
        event->accept();
    }

    void wheelEvent(QWheelEvent* event) override {
        setEventInformation(event->position(), event->modifiers(), event->type());
        const int delta = event->angleDelta().y();
        if (delta > 0)
            interactor_->MouseWheelForwardEvent();
        else if (delta < 0)
            interactor_->MouseWheelBackwardEvent();
        event->accept();
    }

    void enterEvent(QEnterEvent* event) override {
        interactor_->EnterEvent();
        QOpenGLWidget::enterEvent(event);
    }

    void leaveEvent(QEvent* event) override {
        interactor_->LeaveEvent();
        QOpenGLWidget::leaveEvent(event);
    }

  private:
    void updateSize() {
        const double ratio = devicePixelRatioF();
        const int w = std::max(1, int(std::lround(width() * ratio)));
        const int h = std::max(1, int(std::lround(height() * ratio)));
        const int* current = window_->GetSize();
        if (current[0] != w || current[1] != h)
            window_->SetSize(w, h);
        interactor_->UpdateSize(w, h);
    }

    void setEventInformation(QPointF position, Qt::KeyboardModifiers modifiers, QEvent::Type type) {
        updateSize();
        const double ratio = devicePixelRatioF();
        interactor_->SetEventInformationFlipY(
            int(std::lround(position.x() * ratio)), int(std::lround(position.y() * ratio)),
            (modifiers & Qt::ControlModifier) ? 1 : 0, (modifiers & Qt::ShiftModifier) ? 1 : 0, 0,
            type == QEvent::MouseButtonDblClick ? 1 : 0);
    }

    static void onWindowEvent(vtkObject*, unsigned long event, void* clientData, void* callData) {
        auto* self = static_cast<VtkGlWidget*>(clientData);
        switch (event) {
            case vtkCommand::WindowMakeCurrentEvent:
                // Only when not already current: inside paintGL Qt has bound its
                // framebuffer, and makeCurrent() would rebind and blacken the frame.
                if (self->context() && QOpenGLContext::currentContext() != self->context())
                    self->makeCurrent();
                break;
            case vtkCommand::WindowIsCurrentEvent:
                *static_cast<bool*>(callData) =
                    self->context() && QOpenGLContext::currentContext() == self->context();
                break;
            case vtkCommand::WindowSupportsOpenGLEvent:
            case vtkCommand::WindowIsDirectEvent:
                *static_cast<int*>(callData) = 1;
                break;
            case vtkCommand::RenderEvent:
                self->update();
                break;
            default:  // WindowFrameEvent: Qt swaps
                break;
        }
    }

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkNew<vtkGenericRenderWindowInteractor> interactor_;
    vtkNew<vtkInteractorStyleTrackballCamera> style_;
    vtkNew<vtkCallbackCommand> callback_;
    std::vector<unsigned long> observers_;
    unsigned long renderObserver_ = 0;
    bool initialized_ = false;
    QPointF press_;
    bool dragged_ = false;
};

}  // namespace srs::widgets
#endif
