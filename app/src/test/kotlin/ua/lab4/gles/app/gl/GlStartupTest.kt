package ua.lab4.gles.app.gl

import android.content.pm.ApplicationInfo
import org.junit.Assert.assertFalse
import org.junit.Assert.assertTrue
import org.junit.Test
import org.junit.runner.RunWith
import org.robolectric.RobolectricTestRunner
import org.robolectric.RuntimeEnvironment
import org.robolectric.annotation.Config
import ua.lab4.gles.app.Es2OnlyActivityManager
import ua.lab4.gles.engine.gl.CheckedGl

/**
 * What the app asks of the device's GL at start-up: OpenGL ES 3 or a message (ES 3.2 is every test's default
 * device, robolectric.properties), and the checking GL in a debuggable build only.
 */
@RunWith(RobolectricTestRunner::class)
class GlStartupTest {
    private val context get() = RuntimeEnvironment.getApplication()

    @Test
    fun `an ES 3_2 device has ES 3`() = assertTrue(GlStartup.hasEs3(context))

    @Test
    @Config(shadows = [Es2OnlyActivityManager::class])
    fun `an ES 2 device has not`() = assertFalse(GlStartup.hasEs3(context))

    @Test
    fun `a debuggable build checks every GL call, a release build calls GLES32 directly`() {
        val info = context.applicationInfo
        info.flags = info.flags or ApplicationInfo.FLAG_DEBUGGABLE
        assertTrue(GlStartup.backend(context) is CheckedGl)
        info.flags = info.flags and ApplicationInfo.FLAG_DEBUGGABLE.inv()
        assertTrue(GlStartup.backend(context) is AndroidGl)
    }
}
