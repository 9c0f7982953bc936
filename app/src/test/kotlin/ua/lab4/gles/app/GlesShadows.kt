package ua.lab4.gles.app

import android.app.ActivityManager
import android.content.pm.ConfigurationInfo
import org.robolectric.annotation.Implementation
import org.robolectric.annotation.Implements
import org.robolectric.shadows.ShadowActivityManager

/**
 * Robolectric's ActivityManager reports no OpenGL ES version; a phone reports its GPU's. These shadows play a
 * device with ES 3.2 (the default for every test, see robolectric.properties) and one with only ES 2.
 */
@Implements(ActivityManager::class)
class Es32ActivityManager : ShadowActivityManager() {
    @Implementation
    override fun getDeviceConfigurationInfo(): ConfigurationInfo = ConfigurationInfo().apply {
        reqGlEsVersion = 0x30002
    }
}

/** A device that only has OpenGL ES 2. */
@Implements(ActivityManager::class)
class Es2OnlyActivityManager : ShadowActivityManager() {
    @Implementation
    override fun getDeviceConfigurationInfo(): ConfigurationInfo = ConfigurationInfo().apply {
        reqGlEsVersion = 0x20000
    }
}
