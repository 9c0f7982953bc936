// Android Studio / Gradle entry point. Not exercised by CI here (no Gradle, no Google Maven on this machine):
// the Maven reactor (pom.xml) builds the same modules; tools/build-check (BuildModulesTest, Maven only) keeps
// both in step.
pluginManagement {
    repositories {
        google()
        mavenCentral()
        gradlePluginPortal()
    }
}

dependencyResolutionManagement {
    repositoriesMode.set(RepositoriesMode.FAIL_ON_PROJECT_REPOS)
    repositories {
        google()
        mavenCentral()
    }
}

rootProject.name = "Lab4_GLES"
include(":engine", ":cli", ":app", ":desktop")
