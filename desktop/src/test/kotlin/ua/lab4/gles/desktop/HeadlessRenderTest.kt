package ua.lab4.gles.desktop

import org.junit.jupiter.api.AfterAll
import org.junit.jupiter.api.TestInstance
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.gl.HeadlessRenderer

/**
 * The base of a test class that renders on one [HeadlessRenderer] [r] (its own EGL context on Mesa, made with the
 * class's single instance and closed after its last test), run only where headless EGL exists ([NeedsHeadlessGl]).
 * EGL contexts are per thread: JUnit runs a class's tests on the thread that made it.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@ExtendWith(NeedsHeadlessGl::class)
abstract class HeadlessRenderTest(
    /** The renderer every test of the class draws with. */
    protected val r: HeadlessRenderer
) {
    @AfterAll
    fun closeRenderer() = r.close()
}
